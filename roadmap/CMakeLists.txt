# Roadmap builders (MODEL 4): exact geodesic legs and (for comparison) OMPL planners.
# Only this folder links OMPL.
add_library(guardspeed_roadmap
  geodesic.cpp
  exact_roadmap.cpp
  ompl_roadmap.cpp
)
target_include_directories(guardspeed_roadmap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(guardspeed_roadmap PUBLIC guardspeed_core PRIVATE guardspeed_ompl)

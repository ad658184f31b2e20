# Roadmap builders (MODEL 4): exact geodesic legs and OMPL planners. Only this folder links OMPL.
# The builders arrive with the roadmap issue; the dependency target is wired now so that a
# missing OMPL fails at configure time (cmake/dependencies.cmake).
add_library(guardspeed_roadmap_deps INTERFACE)
target_link_libraries(guardspeed_roadmap_deps INTERFACE guardspeed_ompl Eigen3::Eigen)

# The speed program (MODEL 5): closed form, Ipopt, NLopt. Only this folder links Ipopt and NLopt.
add_library(guardspeed_solvers
  speed_program.cpp
  ipopt_solver.cpp
  nlopt_solver.cpp
  joint_program.cpp
)
target_include_directories(guardspeed_solvers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(guardspeed_solvers PUBLIC guardspeed_core PRIVATE PkgConfig::IPOPT NLopt::nlopt_cxx)

# The speed program (MODEL 5): closed form, Ipopt, NLopt. Only this folder links Ipopt and NLopt.
# The solvers arrive with the speed-program issue; the dependency target is wired now.
add_library(guardspeed_solver_deps INTERFACE)
target_link_libraries(guardspeed_solver_deps INTERFACE PkgConfig::IPOPT NLopt::nlopt_cxx Eigen3::Eigen)

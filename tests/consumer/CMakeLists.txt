# A program of someone else's that uses the installed guardspeed: find_package and one header.
cmake_minimum_required(VERSION 3.20)
project(guardspeed_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(guardspeed 0.3 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE guardspeed::guardspeed)

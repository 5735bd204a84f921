# A user's own project linking the installed isolator: proves that
# find_package(faultline COMPONENTS isolation) works from an install prefix.
cmake_minimum_required(VERSION 3.25)
project(faultline_consumer LANGUAGES CXX)
find_package(faultline 0.1 REQUIRED COMPONENTS isolation isolation_yaml)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE faultline::isolation faultline::isolation_yaml)

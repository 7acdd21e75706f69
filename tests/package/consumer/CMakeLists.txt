# A project of someone else's that uses an installed castel through find_package.
cmake_minimum_required(VERSION 3.25)
project(castel_consumer LANGUAGES CXX)
find_package(castel 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE castel::kernel castel::json)

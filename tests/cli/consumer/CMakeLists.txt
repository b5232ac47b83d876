# A project outside FeudalNav: finds the installed framework and registers its own actor.
cmake_minimum_required(VERSION 3.22)
project(consumer CXX C)
set(CMAKE_CXX_STANDARD 17)
find_package(feudalnav REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE feudalnav::framework)

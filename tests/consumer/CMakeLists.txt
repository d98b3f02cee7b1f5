# A minimal downstream project: uses the installed package through find_package(sph).
cmake_minimum_required(VERSION 3.20)
project(sph_consumer LANGUAGES C CXX)
find_package(sph REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE sph::sph sph::coupling)

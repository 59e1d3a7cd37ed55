# A project outside fbverify's tree that uses the installed package (tests/install/check_install.cmake).
cmake_minimum_required(VERSION 3.25)
project(fbverify_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(fbverify 0.2 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fbverify::core)

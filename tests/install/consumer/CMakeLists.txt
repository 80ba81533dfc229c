# A program outside erl2d's tree that uses the installed package (tests/install/install_test.sh).
cmake_minimum_required(VERSION 3.22)
project(erl2d_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(erl2d 0.1 CONFIG REQUIRED)
add_executable(erl2d_consumer main.cpp)
target_link_libraries(erl2d_consumer PRIVATE erl2d::erl2d)

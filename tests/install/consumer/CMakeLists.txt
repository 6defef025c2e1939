# A project outside duet's tree that uses the installed package (tests/install/run.sh).
cmake_minimum_required(VERSION 3.22)
project(duet_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(duet REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE duet::duet)

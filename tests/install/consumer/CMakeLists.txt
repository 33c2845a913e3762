# A project outside the auvplan tree that uses an installed auvplan (tests/install/run_consumer.sh).
cmake_minimum_required(VERSION 3.20)
project(auvplan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(auvplan 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE auvplan::app)

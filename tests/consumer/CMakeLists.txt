# A project that uses an installed graspgen (tests/consumer/run.sh installs it and builds this).
cmake_minimum_required(VERSION 3.20)
project(graspgen_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(graspgen 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE graspgen::graspgen)
target_compile_definitions(consumer PRIVATE GRASPGEN_DATA_DIR="${GRASPGEN_DATA_DIR}")

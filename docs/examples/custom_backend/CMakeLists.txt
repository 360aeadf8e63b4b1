# An out-of-tree project on an installed trajlab (docs/extending.md, "Out of the tree"):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<trajlab prefix> && cmake --build build
#   build/custom_backend
cmake_minimum_required(VERSION 3.18)
project(custom_backend LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(trajlab 0.1 CONFIG REQUIRED)

add_executable(custom_backend main.cc)
target_link_libraries(custom_backend PRIVATE trajlab::trajlab)
# The installed configs (paper.yaml, …), which this example's config includes.
target_compile_definitions(custom_backend PRIVATE TRAJLAB_CONFIG_DIR="${trajlab_CONFIG_DIR}")

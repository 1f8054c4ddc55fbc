# SPDX-License-Identifier: BSD-3-Clause
# An example of another CMake project using an installed RidgeValley: find_package + link.
cmake_minimum_required(VERSION 3.16)
project(RidgeValleyConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(RidgeValley REQUIRED)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE RidgeValley::Filters)

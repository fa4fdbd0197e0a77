# SPDX-License-Identifier: MIT
# A project of its own that uses fdisim only through the installed package (docs/EXTENDING.md,
# path 3): cmake -S tests/install_consumer -B <dir> -DCMAKE_PREFIX_PATH=<fdisim prefix>.
cmake_minimum_required(VERSION 3.19)
project(fdisim_install_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(fdisim 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -ffp-contract=off)
# SMAC-FDI's EKF, and the aircraft file reader to get the paper's aircraft.
target_link_libraries(consumer PRIVATE fdisim::smac_fdi fdisim::config)

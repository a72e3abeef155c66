# A program outside the Decel tree that uses an installed Decel through its CMake package
# (run by install_consumer.cmake with CMAKE_PREFIX_PATH set to the install prefix).
cmake_minimum_required(VERSION 3.22)
project(decel_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(decel 0.1 CONFIG REQUIRED)
add_executable(consumer consumer.cc)
target_link_libraries(consumer PRIVATE decel::decel)
# The installed command, as an imported target.
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/decel_cli.txt CONTENT "$<TARGET_FILE:decel::cli>\n")

# SPDX-License-Identifier: GPL-3.0-or-later
# The fuzz target's own build (Testing/Fuzz/CMakeLists.txt runs it with clang): the core and
# FuzzCore.cxx instrumented for libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer.
cmake_minimum_required(VERSION 3.16)
project(ArtGallerySubmapFuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(CGAL 5.5 REQUIRED)
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -O1)
add_subdirectory("${AGS_CORE_DIR}" core)
add_executable(FuzzCore "${CMAKE_CURRENT_SOURCE_DIR}/../FuzzCore.cxx")
target_link_libraries(FuzzCore PRIVATE ArtGallerySubmapCore)
target_link_options(FuzzCore PRIVATE -fsanitize=fuzzer,address,undefined)

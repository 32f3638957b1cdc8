cmake_minimum_required(VERSION 3.22)
project(btcheck VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(BTCHECK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BTCHECK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BTCHECK_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(nlohmann_json 3.10 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
# The Code-BT linter parses Python with CPython's own parser (embedded, isolated).
find_package(Python3 3.11 REQUIRED COMPONENTS Development.Embed)

# Warnings are errors on project code only (not on third-party headers).
set(BTCHECK_WARNINGS -Wall -Wextra -Werror)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports -Wrestrict false positives inside libstdc++'s std::string operator+ at -O2
  # (GCC bug 105329); they are not about our code.
  list(APPEND BTCHECK_WARNINGS -Wno-restrict)
endif()
if(BTCHECK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Link-time optimisation in optimised builds: node kinds, the engine and the explorer live in
# separate files, and the tick loop calls across them for every node.
include(CheckIPOSupported)
check_ipo_supported(RESULT BTCHECK_IPO_SUPPORTED OUTPUT BTCHECK_IPO_MESSAGE LANGUAGES CXX)
option(BTCHECK_LTO "Link-time optimisation in Release builds (OFF: faster rebuilds while developing)" ON)
if(BTCHECK_IPO_SUPPORTED AND BTCHECK_LTO AND NOT BTCHECK_SANITIZE)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELWITHDEBINFO ON)
endif()

file(GLOB_RECURSE BTCHECK_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(btcheck_lib STATIC ${BTCHECK_LIB_SOURCES})
set_target_properties(btcheck_lib PROPERTIES OUTPUT_NAME btcheck)
target_include_directories(btcheck_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(btcheck_lib PRIVATE ${BTCHECK_WARNINGS})
target_link_libraries(btcheck_lib PUBLIC nlohmann_json::nlohmann_json tinyxml2::tinyxml2 fmt::fmt
                                         Threads::Threads PRIVATE Python3::Python)

file(GLOB BTCHECK_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli/*.cpp)
add_executable(btcheck ${BTCHECK_CLI_SOURCES})
target_compile_options(btcheck PRIVATE ${BTCHECK_WARNINGS})
target_include_directories(btcheck PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(btcheck PRIVATE btcheck_lib CLI11::CLI11)

if(BTCHECK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
  file(GLOB BTCHECK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  add_executable(btcheck_tests ${BTCHECK_TEST_SOURCES})
  target_compile_options(btcheck_tests PRIVATE ${BTCHECK_WARNINGS})
  target_compile_definitions(btcheck_tests PRIVATE
    BTCHECK_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    BTCHECK_BINARY="$<TARGET_FILE:btcheck>")
  target_link_libraries(btcheck_tests PRIVATE btcheck_lib GTest::gtest GTest::gtest_main rapidcheck
                                        Python3::Python)
  add_dependencies(btcheck_tests btcheck)
  include(GoogleTest)
  gtest_discover_tests(btcheck_tests WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60)
endif()

if(BTCHECK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB BTCHECK_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  if(BTCHECK_BENCH_SOURCES)
    add_executable(btcheck_bench ${BTCHECK_BENCH_SOURCES})
    target_compile_options(btcheck_bench PRIVATE ${BTCHECK_WARNINGS})
    target_compile_definitions(btcheck_bench PRIVATE BTCHECK_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(btcheck_bench PRIVATE btcheck_lib benchmark::benchmark)
  endif()
endif()

# libFuzzer targets (fuzz/, docs/testing.md "Fuzzing"): the library instrumented for coverage
# and built with AddressSanitizer and UndefinedBehaviorSanitizer. Clang only.
option(BTCHECK_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(BTCHECK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BTCHECK_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(BTCHECK_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_compile_options(btcheck_lib PRIVATE ${BTCHECK_FUZZ_FLAGS})
  target_link_options(btcheck_lib INTERFACE -fsanitize=address,undefined)
  set_target_properties(btcheck_lib PROPERTIES INTERPROCEDURAL_OPTIMIZATION OFF)
  add_subdirectory(fuzz)
endif()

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
# The Python bindings (python/, docs/python.md) are built for Debian's interpreter when it is
# there, whichever `python3` comes first on PATH; -DPython3_EXECUTABLE=... picks another 3.11.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.11 REQUIRED COMPONENTS Development.Embed OPTIONAL_COMPONENTS Interpreter
             Development.Module)
# pybind11 (Debian's pybind11-dev) builds the module `btcheck` (python/, docs/python.md) when it
# is installed, over the same static module libraries; they are then position-independent.
find_package(pybind11 2.10 CONFIG QUIET)
set(BTCHECK_PYTHON_DEFAULT OFF)
if(pybind11_FOUND AND Python3_Interpreter_FOUND AND Python3_Development.Module_FOUND)
  set(BTCHECK_PYTHON_DEFAULT ON)
endif()
option(BTCHECK_BUILD_PYTHON "Build the Python module btcheck (needs pybind11-dev)"
       ${BTCHECK_PYTHON_DEFAULT})
if(BTCHECK_BUILD_PYTHON)
  if(NOT pybind11_FOUND OR NOT Python3_Development.Module_FOUND)
    message(FATAL_ERROR "BTCHECK_BUILD_PYTHON needs pybind11-dev and Python 3.11's headers "
                        "(tools/install-deps.sh), or -DBTCHECK_BUILD_PYTHON=OFF")
  endif()
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
# The Code-BT linter parses Python with CPython's own parser (embedded, isolated). The library
# is compiled against CPython's headers but not linked with libpython: it opens the library the
# first time it reads code (src/codebt/embedded_python.cpp, docs/codebt.md "Loading Python"), so
# that commands on XML trees never load it.
get_filename_component(BTCHECK_LIBPYTHON_FILE "${Python3_LIBRARIES}" REALPATH)
get_filename_component(BTCHECK_LIBPYTHON_NAME "${BTCHECK_LIBPYTHON_FILE}" NAME)
add_library(btcheck_python_headers INTERFACE)
target_include_directories(btcheck_python_headers SYSTEM INTERFACE ${Python3_INCLUDE_DIRS})
target_compile_definitions(btcheck_python_headers INTERFACE
                           BTCHECK_LIBPYTHON_NAME="${BTCHECK_LIBPYTHON_NAME}")
target_link_libraries(btcheck_python_headers INTERFACE ${CMAKE_DL_LIBS})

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

# One static library per module, each compiled against an include tree that holds only the
# headers of the modules it may use (cmake/modules.cmake): an upward include does not build.
include(cmake/modules.cmake)
find_package(Boost 1.74 REQUIRED)
set(BTCHECK_THIRD_PARTY_json nlohmann_json::nlohmann_json)
set(BTCHECK_THIRD_PARTY_domain nlohmann_json::nlohmann_json)
set(BTCHECK_THIRD_PARTY_tree tinyxml2::tinyxml2)
set(BTCHECK_THIRD_PARTY_sim fmt::fmt Threads::Threads)
set(BTCHECK_THIRD_PARTY_plan fmt::fmt)
set(BTCHECK_THIRD_PARTY_verify fmt::fmt Boost::headers tinyxml2::tinyxml2)
set(BTCHECK_THIRD_PARTY_codebt fmt::fmt nlohmann_json::nlohmann_json)
set(BTCHECK_PRIVATE_THIRD_PARTY_codebt btcheck_python_headers)
set(BTCHECK_THIRD_PARTY_report fmt::fmt nlohmann_json::nlohmann_json tinyxml2::tinyxml2)
# Graphviz (Debian's libgraphviz-dev) draws the pictures, in report only (docs/pictures.md):
# no engine module links it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GRAPHVIZ REQUIRED IMPORTED_TARGET libgvc libcgraph)
pkg_get_variable(BTCHECK_GRAPHVIZ_LIBDIR libgvc libdir)
set(BTCHECK_PRIVATE_THIRD_PARTY_report PkgConfig::GRAPHVIZ ${CMAKE_DL_LIBS})
set(BTCHECK_THIRD_PARTY_check nlohmann_json::nlohmann_json)
set(BTCHECK_THIRD_PARTY_score fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)

# The project version, written once (here) for the CLI and the reports.
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/btcheck/version.hpp @ONLY)

function(btcheck_add_module module)
  set(tree ${CMAKE_CURRENT_BINARY_DIR}/layers/${module})
  file(MAKE_DIRECTORY ${tree}/btcheck)
  btcheck_module_closure(${module} visible)
  # Its own headers, public and private; the public headers of the modules it may use; and
  # the private headers of those that have no public ones (json).
  set(links "include/btcheck/${module}" "btcheck/${module}" "src/${module}" "${module}")
  foreach(used IN LISTS visible)
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/btcheck/${used})
      list(APPEND links "include/btcheck/${used}" "btcheck/${used}")
    else()
      list(APPEND links "src/${used}" "${used}")
    endif()
  endforeach()
  while(links)
    list(POP_FRONT links original link)
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${original} AND NOT IS_SYMLINK ${tree}/${link})
      file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${original} ${tree}/${link} SYMBOLIC)
    endif()
  endwhile()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/*.cpp)
  add_library(btcheck_${module} STATIC ${sources})
  target_include_directories(btcheck_${module} PRIVATE ${tree})
  target_compile_options(btcheck_${module} PRIVATE ${BTCHECK_WARNINGS})
  foreach(used IN LISTS BTCHECK_MODULE_USES_${module})
    target_link_libraries(btcheck_${module} PUBLIC btcheck_${used})
  endforeach()
  target_link_libraries(btcheck_${module} PUBLIC ${BTCHECK_THIRD_PARTY_${module}}
                                          PRIVATE ${BTCHECK_PRIVATE_THIRD_PARTY_${module}})
endfunction()

foreach(module IN LISTS BTCHECK_MODULES)
  btcheck_add_module(${module})
endforeach()
# The two Graphviz plugins the pictures use are opened from here (src/report/tree_picture.cpp).
target_compile_definitions(btcheck_report PRIVATE
  BTCHECK_GRAPHVIZ_PLUGIN_DIR="${BTCHECK_GRAPHVIZ_LIBDIR}/graphviz")

# What the CLI, the tests and the benchmarks link: every module, and all public headers.
add_library(btcheck_lib INTERFACE)
foreach(module IN LISTS BTCHECK_MODULES)
  target_link_libraries(btcheck_lib INTERFACE btcheck_${module})
endforeach()
target_include_directories(btcheck_lib INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                 ${CMAKE_CURRENT_BINARY_DIR}/generated)

file(GLOB BTCHECK_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli/*.cpp)
add_executable(btcheck ${BTCHECK_CLI_SOURCES})
target_compile_options(btcheck PRIVATE ${BTCHECK_WARNINGS})
# cpptoml (Debian's libcpptoml-dev, header-only) reads lint's configuration (tools/cli/lint_config.cpp).
find_path(CPPTOML_INCLUDE_DIR cpptoml.h REQUIRED)
target_include_directories(btcheck PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_include_directories(btcheck SYSTEM PRIVATE ${CPPTOML_INCLUDE_DIR})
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
  # The equivalence test runs Code-BT code in Python itself, so the tests link libpython; the
  # parser then finds its symbols in the process and opens nothing.
  target_link_libraries(btcheck_tests PRIVATE btcheck_lib GTest::gtest GTest::gtest_main rapidcheck
                                        Python3::Python)
  add_dependencies(btcheck_tests btcheck)
  include(GoogleTest)
  gtest_discover_tests(btcheck_tests WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60)
  # Counts heap allocations with its own global operator new, hence a binary of its own.
  add_executable(btcheck_alloc_tests tests/alloc/test_fork_allocations.cpp)
  target_compile_options(btcheck_alloc_tests PRIVATE ${BTCHECK_WARNINGS})
  target_link_libraries(btcheck_alloc_tests PRIVATE btcheck_lib GTest::gtest GTest::gtest_main)
  gtest_discover_tests(btcheck_alloc_tests WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DBTCHECK_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layering.cmake)
  # The build refuses an upward include: compiled against the tree module's include tree, a
  # file that includes a sim header does not find it, while one that includes a header of a
  # module below (diagnostics) builds.
  set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/layering-probes)
  file(WRITE ${probe_dir}/upward.cpp "#include \"btcheck/sim/simulate.hpp\"\n")
  file(WRITE ${probe_dir}/downward.cpp "#include \"btcheck/diagnostics/diagnostics.hpp\"\n")
  foreach(probe upward downward)
    add_test(NAME layering_${probe}_include
             COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only
                     -I${CMAKE_CURRENT_BINARY_DIR}/layers/tree ${probe_dir}/${probe}.cpp)
  endforeach()
  set_tests_properties(layering_upward_include PROPERTIES
                       PASS_REGULAR_EXPRESSION "btcheck/sim/simulate.hpp: No such file or directory")
  # The pictures in a real browser (tests/browser/check_pages.py, docs/pictures.md): headless
  # Chromium loads `score --html` and `simulate --svg` over the DevTools protocol and fails on
  # any console error or failed request. Without chromium the script exits 77 and ctest lists
  # the test as skipped, never as passed.
  find_program(BTCHECK_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)  # Debian's, first
  find_program(BTCHECK_PYTHON3 python3 REQUIRED)
  add_test(NAME browser_pictures
           COMMAND ${BTCHECK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tests/browser/check_pages.py
                   $<TARGET_FILE:btcheck> ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(browser_pictures PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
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
  # Plan -> generate -> simulate over every BEHAVIOR-1K activity (docs/household-scale.md).
  add_executable(btcheck_scale ${CMAKE_CURRENT_SOURCE_DIR}/bench/scale/household_scale.cpp)
  target_compile_options(btcheck_scale PRIVATE ${BTCHECK_WARNINGS})
  target_link_libraries(btcheck_scale PRIVATE btcheck_lib)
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
  # Every module is instrumented (coverage for libFuzzer, the sanitizers); the targets link them
  # through btcheck_lib.
  foreach(module IN LISTS BTCHECK_MODULES)
    target_compile_options(btcheck_${module} PRIVATE ${BTCHECK_FUZZ_FLAGS})
    set_target_properties(btcheck_${module} PROPERTIES INTERPROCEDURAL_OPTIMIZATION OFF)
  endforeach()
  target_link_options(btcheck_lib INTERFACE -fsanitize=address,undefined)
  add_subdirectory(fuzz)
endif()

# The Python module (python/, docs/python.md): the top of the layering, over btcheck_lib;
# nothing in src/ includes it.
if(BTCHECK_BUILD_PYTHON)
  add_subdirectory(python)
endif()

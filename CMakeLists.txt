cmake_minimum_required(VERSION 3.25)
project(m2m_mapd VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(M2M_WERROR "Treat warnings as errors" OFF)
option(M2M_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(M2M_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(M2M_FUZZ "Build the libFuzzer targets (clang only; scripts/fuzz.sh)" OFF)
option(M2M_BUILD_PYTHON "Build the m2m Python module (python/; needs pybind11)" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # replay segments (lib/replay/replay_format.cpp)
if(TARGET yaml-cpp::yaml-cpp)
  set(M2M_YAML yaml-cpp::yaml-cpp)
else()
  set(M2M_YAML yaml-cpp)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# g++ 12 reports false -Wrestrict positives on std::string concatenation at -O2/-O3
# (GCC bug 105651); they are not in our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(M2M_WERROR)
  add_compile_options(-Werror)
endif()
if(M2M_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # GCC warns "may be used uninitialized" inside libstdc++'s <regex> (pulled in by Catch2) once the
  # sanitizers change inlining: a false positive that -Werror (CI) would turn into a failed build.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(M2M_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # GCC warns "may be used uninitialized" inside libstdc++'s <regex> (pulled in by Catch2) once the
  # sanitizers change inlining: a false positive that -Werror (CI) would turn into a failed build.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

# Git revision, echoed into every results file. Defined on the two files that print it only, so a
# new revision recompiles those two and not the whole tree.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE M2M_GIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT M2M_GIT)
  set(M2M_GIT "unknown")
endif()

include(GNUInstallDirs)
# The data root (lib/util/data_dir.hpp): the environment variable M2M_DATA_DIR, else this.
get_filename_component(M2M_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)
set(M2M_DEFAULT_DATA_DIR ${M2M_SHARED_DIR}/data CACHE PATH
    "The data root when the environment variable M2M_DATA_DIR is not set")

# One concept per file pair; sources are globbed so a new pair needs no CMake edit.
file(GLOB_RECURSE M2M_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lib/*.cpp)
add_library(m2m STATIC ${M2M_LIB_SOURCES})
# Installed headers keep their include paths under include/m2m (`#include "alloc/allocator.hpp"`).
target_include_directories(m2m PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/lib>
                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/m2m>)
# nanoflann's header warns under g++ 12 -O3; it is a SYSTEM include (DESIGN.md §5).
get_target_property(NANOFLANN_INC nanoflann::nanoflann INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(m2m SYSTEM PUBLIC $<BUILD_INTERFACE:${NANOFLANN_INC}>)
target_link_libraries(m2m PUBLIC Eigen3::Eigen ${M2M_YAML} nlohmann_json::nlohmann_json Threads::Threads
                      ZLIB::ZLIB $<INSTALL_INTERFACE:nanoflann::nanoflann>)
# Position-independent, so that a shared object (a Python module) can link the static libraries.
set_target_properties(m2m PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core)
set_source_files_properties(${CMAKE_SOURCE_DIR}/lib/util/data_dir.cpp PROPERTIES
                            COMPILE_DEFINITIONS "M2M_DEFAULT_DATA_DIR=\"${M2M_DEFAULT_DATA_DIR}\"")

# The experiment runner (config -> sweep -> runs -> results) and the command line (cli.hpp) are a
# library of their own so that tests and other programs link them; the `m2m` command is
# experiments/main.cpp on top.
file(GLOB M2M_EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/experiments/*.cpp)
list(REMOVE_ITEM M2M_EXPERIMENT_SOURCES ${CMAKE_SOURCE_DIR}/experiments/main.cpp)
set_source_files_properties(${CMAKE_SOURCE_DIR}/experiments/results.cpp
                            ${CMAKE_SOURCE_DIR}/experiments/cli.cpp PROPERTIES
                            COMPILE_DEFINITIONS "M2M_VERSION=\"${PROJECT_VERSION}\";M2M_GIT=\"${M2M_GIT}\"")
add_library(m2m_experiments STATIC ${M2M_EXPERIMENT_SOURCES})
target_include_directories(m2m_experiments PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/experiments>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/m2m>)
target_link_libraries(m2m_experiments PUBLIC m2m PRIVATE CLI11::CLI11)
set_target_properties(m2m_experiments PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME experiments)
# m2m::m2m, what other projects link (find_package(m2m)): the libraries and the command line.
add_library(m2m_package INTERFACE)
target_link_libraries(m2m_package INTERFACE m2m_experiments)
set_target_properties(m2m_package PROPERTIES EXPORT_NAME m2m)
add_library(m2m::m2m ALIAS m2m_package)
# The browser viewer of `m2m replay` (experiments/viewer/) is compiled into the command: CMake reads
# its files into a generated header, so the page needs no build step and no files at run time.
set(M2M_VIEWER_DIR ${CMAKE_SOURCE_DIR}/experiments/viewer)
file(READ ${M2M_VIEWER_DIR}/viewer.html M2M_VIEWER_HTML)
file(READ ${M2M_VIEWER_DIR}/viewer.css M2M_VIEWER_CSS)
file(READ ${M2M_VIEWER_DIR}/viewer.js M2M_VIEWER_JS)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${M2M_VIEWER_DIR}/viewer.html
             ${M2M_VIEWER_DIR}/viewer.css ${M2M_VIEWER_DIR}/viewer.js)
configure_file(${M2M_VIEWER_DIR}/viewer_assets.hpp.in ${CMAKE_BINARY_DIR}/generated/viewer_assets.hpp
               @ONLY)
target_include_directories(m2m_experiments PRIVATE ${CMAKE_BINARY_DIR}/generated)
add_executable(m2m_cli ${CMAKE_SOURCE_DIR}/experiments/main.cpp)
set_target_properties(m2m_cli PROPERTIES OUTPUT_NAME m2m)
target_link_libraries(m2m_cli PRIVATE m2m_experiments CLI11::CLI11)

# The package: `cmake --install build --prefix P` installs the libraries, the headers under
# P/include/m2m, the m2m command, and P/lib/cmake/m2m for find_package(m2m CONFIG).
include(CMakePackageConfigHelpers)
install(TARGETS m2m m2m_experiments m2m_package EXPORT m2mTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS m2m_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/lib/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/m2m
        FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${CMAKE_SOURCE_DIR}/experiments/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/m2m
        FILES_MATCHING PATTERN "*.hpp" PATTERN viewer EXCLUDE)
set(M2M_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/m2m)
install(EXPORT m2mTargets NAMESPACE m2m:: DESTINATION ${M2M_CMAKE_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/m2mConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/m2mConfig.cmake INSTALL_DESTINATION ${M2M_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/m2mConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/m2mConfig.cmake ${CMAKE_BINARY_DIR}/m2mConfigVersion.cmake
        DESTINATION ${M2M_CMAKE_DIR})

enable_testing()
find_package(Catch2 2 REQUIRED)
include(Catch)
file(GLOB M2M_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
add_executable(m2m_tests ${M2M_TEST_SOURCES})
target_link_libraries(m2m_tests PRIVATE m2m_experiments Catch2::Catch2)
target_compile_definitions(m2m_tests PRIVATE M2M_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           M2M_CLI="$<TARGET_FILE:m2m_cli>")
add_dependencies(m2m_tests m2m_cli)
catch_discover_tests(m2m_tests)
# Issue 6: a 4-shard sweep through a real single-node Slurm that the script starts itself on
# loopback; it exits 77 (skipped) when slurm-wlm and munge cannot be installed or run.
add_test(NAME slurm_sweep
         COMMAND ${CMAKE_SOURCE_DIR}/scripts/slurm/test_slurm.sh $<TARGET_FILE:m2m_cli>)
set_tests_properties(slurm_sweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 360 LABELS slurm)
# Issue 13: the replay page in headless Chromium (a screenshot's pixels against the replay, no
# script errors); it exits 77 (skipped) when chromium cannot be installed or run.
add_test(NAME viewer_browser
         COMMAND ${CMAKE_SOURCE_DIR}/scripts/viewer/test_viewer.sh $<TARGET_FILE:m2m_cli>)
set_tests_properties(viewer_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS browser)
# The package from the outside: install into build/install_example/, build
# examples/custom_allocator against it and run its sweep (skipped, 77, in sanitizer builds).
if(M2M_SANITIZE OR M2M_FUZZ)
  set(M2M_INSTRUMENTED ON)
else()
  set(M2M_INSTRUMENTED OFF)
endif()
add_test(NAME install_example
         COMMAND ${CMAKE_SOURCE_DIR}/scripts/test_install_example.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CXX_COMPILER} ${CMAKE_BUILD_TYPE} ${M2M_WERROR}
                 ${M2M_INSTRUMENTED})
# About 40 s on an idle 2-core machine (three files to compile); the timeout allows for a loaded one.
set_tests_properties(install_example PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS install)
# The committed paper tables describe today's code: seed 1 of a few cells rerun in full, each run
# within its cell's 95% CI (skipped, 77, in sanitizer builds). About 2 minutes of CPU.
add_test(NAME paper_tables_check
         COMMAND ${CMAKE_SOURCE_DIR}/scripts/check_paper_tables.sh $<TARGET_FILE:m2m_cli>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/paper_tables_check ${M2M_INSTRUMENTED})
set_tests_properties(paper_tables_check PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200 LABELS paper)
# Every relative link of README.md and docs/*.md resolves, and every config they name validates.
add_test(NAME docs_check
         COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/check_docs.py --m2m $<TARGET_FILE:m2m_cli>
                 --root ${CMAKE_SOURCE_DIR} --default-data-dir ${M2M_DEFAULT_DATA_DIR}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(docs_check PROPERTIES TIMEOUT 300 LABELS docs)

# Issue 24: the `m2m` Python module (python/), another front end over the experiment runner.
add_subdirectory(python)

if(M2M_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB M2M_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  add_executable(m2m_bench ${M2M_BENCH_SOURCES})
  target_link_libraries(m2m_bench PRIVATE m2m benchmark::benchmark benchmark::benchmark_main)
endif()

if(M2M_FUZZ)
  foreach(target fuzz_map_parser fuzz_config)
    add_executable(${target} ${CMAKE_SOURCE_DIR}/tests/fuzz/${target}.cpp)
    target_link_libraries(${target} PRIVATE m2m_experiments)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

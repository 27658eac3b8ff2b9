cmake_minimum_required(VERSION 3.20)
project(allgrasp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
# Distributed search over the ranks of an MPI job (OpenMPI from Debian).
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(GTest REQUIRED)
# Robot descriptions: URDF through urdfdom (which reports through console_bridge), MuJoCo MJCF
# through tinyxml2 (Debian liburdfdom-dev, libtinyxml2-dev).
# (Their CMake packages, not pkg-config: urdfdom's .pc file gives /usr/include in a form CMake
# does not recognise as a system folder, and an explicit -I/usr/include breaks libstdc++.)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED CONFIG)
# Collision distances at configurations (Debian libfcl-dev).
find_package(fcl REQUIRED)

# Soundness: interval code relies on IEEE round-to-nearest and exact error-free transformations;
# contraction into FMA or fast-math reassociation would break them.
set(ALLGRASP_FP_FLAGS -ffp-contract=off -fno-fast-math -frounding-math)
# -Wno-restrict: GCC 12 reports false positives inside std::string concatenation (GCC bug 105329).
set(ALLGRASP_WARNINGS -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# Sanitized builds (docs/reliability.md): -DALLGRASP_SANITIZE=address,undefined or =thread
# instruments every target of the project; any report aborts the program, so a test fails.
set(ALLGRASP_SANITIZE "" CACHE STRING "sanitizers to build with (-fsanitize=...), e.g. address,undefined")
if(ALLGRASP_SANITIZE)
  add_compile_options(-fsanitize=${ALLGRASP_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer $<IF:$<CXX_COMPILER_ID:Clang>,-gline-tables-only,-g1>)
  add_link_options(-fsanitize=${ALLGRASP_SANITIZE})
endif()
# libFuzzer harnesses of the readers (fuzz/, clang only): -DALLGRASP_FUZZ=ON; the library gets
# the fuzzer's coverage instrumentation.
option(ALLGRASP_FUZZ "build the libFuzzer harnesses in fuzz/ (needs clang)" OFF)
if(ALLGRASP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

file(GLOB_RECURSE ALLGRASP_SOURCES CONFIGURE_DEPENDS src/allgrasp/*.cpp)
list(FILTER ALLGRASP_SOURCES EXCLUDE REGEX ".*/app/main\\.cpp$")
add_library(allgrasp_core STATIC ${ALLGRASP_SOURCES})
# The Python module (python/) links the core into a shared object.
set_target_properties(allgrasp_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(allgrasp_core PUBLIC src)
target_compile_options(allgrasp_core PRIVATE ${ALLGRASP_WARNINGS} PUBLIC ${ALLGRASP_FP_FLAGS})
target_link_libraries(allgrasp_core PUBLIC PkgConfig::CLP Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp
                      Threads::Threads MPI::MPI_CXX urdfdom::urdfdom_model tinyxml2::tinyxml2 fcl)

add_executable(allgrasp src/allgrasp/app/main.cpp)
target_compile_options(allgrasp PRIVATE ${ALLGRASP_WARNINGS})
target_link_libraries(allgrasp PRIVATE allgrasp_core CLI11::CLI11)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
# An instrumented module cannot load into the uninstrumented interpreter: no Python module in
# sanitized or fuzzing builds.
if(NOT ALLGRASP_SANITIZE AND NOT ALLGRASP_FUZZ)
  add_subdirectory(python)
endif()
if(ALLGRASP_FUZZ)
  add_subdirectory(fuzz)
endif()

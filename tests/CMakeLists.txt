include(GoogleTest)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)

# One test program per library layer, mirroring src/allgrasp/<layer>.
function(allgrasp_layer_test layer)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${layer} ${sources})
  target_compile_options(test_${layer} PRIVATE ${ALLGRASP_WARNINGS})
  target_link_libraries(test_${layer} PRIVATE allgrasp_core GTest::gtest_main ${ARGN})
  target_include_directories(test_${layer} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${layer} PRIVATE
    ALLGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ALLGRASP_BINARY="$<TARGET_FILE:allgrasp>"
    ALLGRASP_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${layer}."
                       PROPERTIES LABELS ${layer} TIMEOUT 600)
endfunction()

allgrasp_layer_test(interval PkgConfig::MPFR)
allgrasp_layer_test(system)
allgrasp_layer_test(solver)
allgrasp_layer_test(hand)
# The fuzzers' corpora and past crashes replayed (fuzz_regressions_test.cpp).
target_include_directories(test_hand PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
allgrasp_layer_test(app)
if(TARGET test_app)
  add_dependencies(test_app allgrasp)
  # 100 kill-and-resume trials (docs/reliability.md); make test runs 3 of them.
  add_test(NAME app.FaultsLong.RandomKillsAndResumes
           COMMAND test_app --gtest_filter=Scale.RandomKillsAndResumesLoseNothing)
  set_tests_properties(app.FaultsLong.RandomKillsAndResumes PROPERTIES LABELS long TIMEOUT 7200
                       ENVIRONMENT ALLGRASP_FAULT_TRIALS=100)
endif()

# The viewer in headless Chromium (Debian packages chromium, libjs-three, libpng-dev).
pkg_check_modules(PNG IMPORTED_TARGET libpng)
if(PNG_FOUND)
  allgrasp_layer_test(browser PkgConfig::PNG)
  add_dependencies(test_browser allgrasp)
endif()

# Reliability builds (issue #7, docs/reliability.md).
#
#   -DRISKPATH_SANITIZE=ON   everything with ASan + UBSan (g++ or clang), e.g. build-asan
#   -DRISKPATH_FUZZ=ON       the libFuzzer targets under fuzz/, the library instrumented for them;
#                            needs CC=clang CXX=clang++ (Debian's clang-14, libclang-rt-14-dev)
#   -DRISKPATH_WITH_COMPARE=OFF  leaves out the pagmo-based comparison (riskpath compare), which
#                            compiles slowly; the sanitizer and fuzz builds in .ci/run use it.
#   RISKPATH_SWEEP_COUNT     random scenarios of the property sweep CTest runs (default 10000).
#   RISKPATH_CHAIN_SWEEP_COUNT  random scenarios of its --chain part (several risks, bending roads;
#                            default 60: each plan takes up to seconds).

set(RISKPATH_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)

if(RISKPATH_SANITIZE)
  add_compile_options(${RISKPATH_SANITIZER_FLAGS} -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

if(RISKPATH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RISKPATH_FUZZ=ON needs clang (CC=clang CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

# The fuzz targets: fuzz_<name> from fuzz/fuzz_<name>.cpp, linked with libFuzzer's main.
function(riskpath_add_fuzzers)
  if(NOT RISKPATH_FUZZ)
    return()
  endif()
  foreach(name scenario evaluate simulate compare)
    add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE riskpath::riskpath)
    target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endfunction()

# The randomized property sweep (tests/property_sweep.cpp): `riskpath_sweep --count N --seed S`,
# run by CTest with RISKPATH_SWEEP_COUNT scenarios.
function(riskpath_add_sweep)
  add_executable(riskpath_sweep ${CMAKE_CURRENT_SOURCE_DIR}/tests/property_sweep.cpp)
  target_link_libraries(riskpath_sweep PRIVATE riskpath::riskpath fmt::fmt)
  target_include_directories(riskpath_sweep PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(riskpath_sweep PRIVATE -Wall -Wextra -Wpedantic)
  add_test(NAME PropertySweep COMMAND riskpath_sweep --count ${RISKPATH_SWEEP_COUNT} --seed 1)
  set_tests_properties(PropertySweep PROPERTIES TIMEOUT 1200 COST 1000)  # long: start it first
  add_test(NAME ChainPropertySweep COMMAND riskpath_sweep --chain --count ${RISKPATH_CHAIN_SWEEP_COUNT} --seed 1)
  set_tests_properties(ChainPropertySweep PROPERTIES TIMEOUT 600 COST 900)
endfunction()

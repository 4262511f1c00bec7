# libFuzzer targets (MPCG_FUZZ=ON; cmake/MpcgFuzz.cmake instruments the
# tree). Each has a seed corpus in corpus/<name>/; scripts/fuzz.sh builds and
# runs them all, and ctest -L fuzz runs them here too:
#   fuzz_<name>_corpus  every seed once (a regression test, seconds)
#   fuzz_<name>         fuzzing for MPCG_FUZZ_SECONDS on a copy of the corpus
set(MPCG_FUZZ_SECONDS 60 CACHE STRING "Seconds of fuzzing per target under ctest -L fuzz")
set(MPCG_FUZZ_TARGETS "" CACHE INTERNAL "")

# mpcg_add_fuzzer(NAME SOURCE LIBS ... [DICT FILE]): one libFuzzer binary in
# build-fuzz/fuzz/, and its two ctest entries.
function(mpcg_add_fuzzer name source)
  cmake_parse_arguments(ARG "" "DICT" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} mpcg_messages)  # fuzz_util.hpp
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  mpcg_set_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(dict "")
  if(ARG_DICT)
    set(dict ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_DICT})
  endif()
  set(runner ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh)
  add_test(NAME ${name}_corpus COMMAND ${runner} --replay $<TARGET_FILE:${name}> ${corpus})
  add_test(NAME ${name}
           COMMAND ${runner} $<TARGET_FILE:${name}> ${corpus} ${MPCG_FUZZ_SECONDS} ${dict})
  set_tests_properties(${name}_corpus ${name} PROPERTIES LABELS fuzz)
  set_tests_properties(${name} PROPERTIES TIMEOUT 0 ENVIRONMENT
                       "MPCG_FUZZ_ARTIFACTS=${PROJECT_BINARY_DIR}/fuzz-artifacts/${name}")
  set(MPCG_FUZZ_TARGETS ${MPCG_FUZZ_TARGETS} ${name} CACHE INTERNAL "")
endfunction()

mpcg_add_fuzzer(fuzz_message_checks fuzz_message_checks.cpp LIBS mpcg_checks mpcg_messages)
mpcg_add_fuzzer(fuzz_guidance_service fuzz_guidance_service.cpp LIBS mpcg_guidance_service)
mpcg_add_fuzzer(fuzz_low_level_service fuzz_low_level_service.cpp LIBS mpcg_low_level_service)
mpcg_add_fuzzer(fuzz_scenario_config fuzz_scenario_config.cpp LIBS mpcg_simulation mpcg_checks
                DICT yaml.dict)
mpcg_add_fuzzer(fuzz_tuning_config fuzz_tuning_config.cpp LIBS mpcg_tuning
                DICT yaml.dict)
mpcg_add_fuzzer(fuzz_log_csv fuzz_log_csv.cpp LIBS mpcg_simulation DICT csv.dict)

# All of them at once: cmake --build build-fuzz --target mpcg_fuzzers
add_custom_target(mpcg_fuzzers DEPENDS ${MPCG_FUZZ_TARGETS})

# The fuzz build (-DMPCG_FUZZ=ON, clang only): every object in the tree gets
# libFuzzer's coverage instrumentation and AddressSanitizer +
# UndefinedBehaviorSanitizer, so a bug inside a library the fuzz targets
# link is found too. UB aborts (no recovery): libFuzzer then keeps the input.
# The fuzz targets themselves add -fsanitize=fuzzer (libFuzzer's main).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MPCG_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ "
                      "-DCMAKE_C_COMPILER=clang, or scripts/fuzz.sh")
endif()
set(MPCG_SANITIZERS address,undefined)
add_compile_options(-fsanitize=fuzzer-no-link,${MPCG_SANITIZERS} -fno-sanitize-recover=all
                    -fno-omit-frame-pointer)
add_link_options(-fsanitize=${MPCG_SANITIZERS})

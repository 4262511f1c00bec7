# One place for the warning set, applied per target with mpcg_set_warnings().
function(mpcg_set_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion
      -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
      # GCC 12 reports std::map copies inside aggregates as maybe-uninitialized
      # (a known false positive of its -O2 flow analysis); clang has no such option.
      $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>>
    $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Wpedantic>)
endfunction()

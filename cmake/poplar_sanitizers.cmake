# Whole-project instrumentation (docs/robustness.md):
# - POPLAR_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer (any UB report aborts the program);
# - POPLAR_FUZZ: the same plus libFuzzer coverage instrumentation, and the fuzz targets of tests/fuzz (clang only).
set(POPLAR_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
if(POPLAR_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "POPLAR_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link ${POPLAR_SANITIZER_FLAGS})
    add_link_options(${POPLAR_SANITIZER_FLAGS})
elseif(POPLAR_SANITIZE)
    add_compile_options(${POPLAR_SANITIZER_FLAGS})
    add_link_options(${POPLAR_SANITIZER_FLAGS})
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        # GCC documents false -Wmaybe-uninitialized reports under -fsanitize=address (e.g. inside <regex>).
        add_compile_options(-Wno-maybe-uninitialized)
    endif()
endif()

# libFuzzer targets (RRL_BUILD_FUZZ=ON). They need clang: configure a separate build dir with
# -DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh does, with RRL_SANITIZE=ON so that the rrl
# library is built with AddressSanitizer and UndefinedBehaviorSanitizer too).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(STATUS "rrl: RRL_BUILD_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}; "
                 "skipping the fuzz targets (configure with -DCMAKE_CXX_COMPILER=clang++)")
  return()
endif()

function(rrl_add_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE rrl::rrl)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

rrl_add_fuzzer(controller_reader_fuzz)

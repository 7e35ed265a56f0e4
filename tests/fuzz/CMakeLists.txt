# Fuzz harnesses of the parsers (scripts/fuzz runs them with libFuzzer in a clang build with
# FSI_FUZZ=ON). In the normal build each harness is replayed over its seed corpus and every
# regression input by the suite (FuzzReplay.<harness>).
set(_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
function(fsi_fuzz_harness name)
  if(FSI_FUZZ)
    add_executable(fuzz_${name} ${name}Fuzzer.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  else()
    add_executable(fuzz_replay_${name} ${name}Fuzzer.cpp FuzzReplayMain.cpp)
    target_link_libraries(fuzz_replay_${name} PRIVATE ${ARGN})
    add_test(NAME FuzzReplay.${name}
             COMMAND fuzz_replay_${name} ${_fuzz_dir}/corpus/${name} ${_fuzz_dir}/regressions/${name})
    set_tests_properties(FuzzReplay.${name} PROPERTIES TIMEOUT 120 ENVIRONMENT "OMP_NUM_THREADS=1")
  endif()
endfunction()

fsi_fuzz_harness(Case fsi_app fsi_structure fsi_fluid fsi_coupler)
fsi_fuzz_harness(TimeTable fsi_common)
fsi_fuzz_harness(Fsimesh fsi_fv)
fsi_fuzz_harness(GmshMsh fsi_fv_gmsh)
fsi_fuzz_harness(Checkpoint fsi_coupler_local)

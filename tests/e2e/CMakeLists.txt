# End-to-end tests: the real programs over DDS on loopback.
set(_env "FSI_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};FSI_SOURCE=${PROJECT_SOURCE_DIR}")
foreach(name prescribed_opening hinged_plate valve_2d kill_process checkpoint_resume_remesh invalid_samples hung_solver checkpoint_crash run_guards secure_run concurrent_runs bad_config default_case network_namespaces late_start_and_interrupt loopback_only compare_coupling long_operation valve_3d)
  add_test(NAME e2e_${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh)
  set_tests_properties(e2e_${name} PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 300 RUN_SERIAL TRUE)
endforeach()
set_tests_properties(e2e_valve_3d PROPERTIES TIMEOUT 600) # two runs of the 3-D valve, each within 280 s
# One test per configuration of checkpoint_resume.sh, each with its own time limit.
foreach(config lumped-weak lumped-iqn fv-weak fv-iqn)
  add_test(NAME e2e_checkpoint_resume_${config} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_resume.sh ${config})
  set_tests_properties(e2e_checkpoint_resume_${config} PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 300 RUN_SERIAL TRUE)
endforeach()

# A foreign participant that publishes invalid or hostile samples into a run (invalid_samples, secure_run).
add_executable(fsi-test-inject Inject.cpp)
target_link_libraries(fsi-test-inject PRIVATE fsi_transport)

# Tests of the finite-volume fluid model (meshes are generated with the gmsh API at run time).
add_executable(test_fluid_fv
  AddedInertiaTest.cpp
  AmgTest.cpp
  CheckpointTest.cpp
  ConvectionBlendTest.cpp
  FvTestMeshes.cpp
  GeometricConservationTest.cpp
  GradientTest.cpp
  MeshMotionTest.cpp
  MovingMeshTest.cpp
  MovingWallTest.cpp
  NonOrthLimitTest.cpp
  MeshTest.cpp
  ModelTest.cpp
  CavityTest.cpp
  PoiseuilleTest.cpp
  RemeshTest.cpp
  StepReportTest.cpp
  CylinderTest.cpp
  LoadsTest.cpp
  PressureDifferencesTest.cpp
  TotalPressureTest.cpp
  WindkesselTest.cpp
  WomersleyTest.cpp
  ValveMeshTest.cpp
  SliverPeelingTest.cpp
)
target_include_directories(test_fluid_fv PRIVATE ${GMSH_INCLUDE_DIR})
# the DFG test meshes the case folder's geometry script
# the valve mesh tests run fsi-mesh on the case folders' parametric geometry scripts
target_compile_definitions(test_fluid_fv PRIVATE FSI_FV_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
                                              FSI_MESH_TOOL="$<TARGET_FILE:fsi-mesh>")
target_link_libraries(test_fluid_fv PRIVATE fsi_fv_gmsh ${GMSH_LIBRARY} GTest::gtest_main)
add_dependencies(test_fluid_fv fsi-mesh) # the model tests read meshes through fsi-mesh
# One OpenMP thread per test (ctest -j runs tests side by side; spinning threads on a busy machine
# are many times slower); the AMG test sets its own thread count to exercise the threaded code.
gtest_discover_tests(test_fluid_fv DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_NUM_THREADS=1")

# The case folders cases/fv_* run stand-alone through fsi-fluid (meshed from their .geo at start-up),
# shortened where the checked figure allows it; each checks a figure of the case README.
set(FV_CASE_RUNNER ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh)
set(FV_FLUID $<TARGET_FILE:fsi-fluid>)
function(fv_case_test name case end)
  add_test(NAME FvCase.${name}
           COMMAND ${FV_CASE_RUNNER} ${FV_FLUID} ${PROJECT_SOURCE_DIR}/cases/${case}/case.toml
                   ${CMAKE_CURRENT_BINARY_DIR}/case-output/${case} ${end} ${ARGN})
  set_tests_properties(FvCase.${name} PROPERTIES TIMEOUT 120 LABELS fv ENVIRONMENT "OMP_NUM_THREADS=1")
endfunction()
# Re 100 cavity to steady state (960 steps, about 1 s): centre u, README -0.2075 (Ghia -0.20581)
fv_case_test(Cavity fv_cavity 12.0 "probes.csv|centre_ux|-0.2075|0.002" "probes.csv|vortex_ux|0.0039|0.002")
# DFG 2D-1, 3 s of 10 (drag and pressure drop steady by then), against the published values
# (Schaefer & Turek 1996): c_D 5.5795 within 0.2 %, delta p 0.11752 Pa within 0.5 %
fv_case_test(Dfg2D1 fv_dfg2d1 3.0 "forces.csv|2*(cylinder_Fpx+cylinder_Fvx)/(0.04*0.1*0.01)|5.5795|0.011"
             "probes.csv|front_p-back_p|0.11752|0.0006")
# Poiseuille, 60 steps: axis u 1.008, patch-mean pressure drop 3.152 Pa (exact 1 and 3.2 Pa)
fv_case_test(Poiseuille fv_poiseuille 12.0 "probes.csv|axis_ux|1.008|0.005" "flow.csv|inlet_pmean-outlet_pmean|3.152|0.03")
# Womersley, two periods from rest: peak velocities of the second period on the axis 0.1291 m/s,
# at R/2 0.1007 m/s (exact amplitudes 0.1305 and 0.1021 m/s)
fv_case_test(Womersley fv_womersley 34.906585039886591 "probes.csv|max(axis_ux)@17.4532925|0.1291|0.002"
             "probes.csv|max(half_radius_ux)@17.4532925|0.1007|0.002")
# DFG 3D-1Z on 6.9k tetrahedra at dt = 0.005 s (800 steps) with skewness_gradient = "corrected_gauss":
# the largest Courant number of the output rows from t = 2 s stays at 0.61 (with the cell gradients
# it reaches 177 by t = 2 s, the run diverging); c_D 5.74 at t = 4 s, within 10 % of the
# benchmark's 6.18533 on this coarse mesh
fv_case_test(Dfg3D1zSmallSteps fv_dfg3d1z 4.0 "set:time.dt=0.005" "set:fluid.mesh_parameters.hmin=0.04"
             "set:fluid.mesh_parameters.hmax=0.08" "set:fluid.skewness_gradient=\"corrected_gauss\""
             "flow.csv|max(courant)@2|0.6|0.05" "forces.csv|2*(cylinder_Fpx+cylinder_Fvx)/(0.04*0.1*0.41)|6.18533|0.62")

# Leaflet inertia of the sjm27 geometry parameters against the study's 9.51e-9 kg m^2 (10 %)
add_test(NAME ValveLeafletInertia COMMAND python3 ${PROJECT_SOURCE_DIR}/cases/sjm27_2d/leaflet_inertia.py)

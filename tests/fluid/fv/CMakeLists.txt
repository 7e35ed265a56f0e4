# Tests of the finite-volume fluid model (meshes are generated with the gmsh API at run time).
add_executable(test_fluid_fv
  FvTestMeshes.cpp
  MeshTest.cpp
  ModelTest.cpp
  CavityTest.cpp
  PoiseuilleTest.cpp
  CylinderTest.cpp
  WomersleyTest.cpp
)
target_include_directories(test_fluid_fv PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(test_fluid_fv PRIVATE fsi_fv ${GMSH_LIBRARY} GTest::gtest_main)
gtest_discover_tests(test_fluid_fv DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

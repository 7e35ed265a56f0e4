# Unit tests of the hinged valve structure: integrators against closed forms, stop law, model, factory.
add_executable(test_structure
  CheckpointTest.cpp
  GeneralizedAlphaTest.cpp
  test_integrators.cpp
  test_stops.cpp
  test_model.cpp
  test_factory.cpp)
target_link_libraries(test_structure PRIVATE fsi_structure GTest::gtest_main)
gtest_discover_tests(test_structure)

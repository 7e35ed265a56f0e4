# fsi_coupler: coupling schemes, accelerations and the links to the solvers.
add_library(fsi_coupler STATIC
  AccelerationFactory.cpp
  AitkenAcceleration.cpp
  CouplingData.cpp
  CouplingRun.cpp
  CouplingSchemeFactory.cpp
  CouplingSettings.cpp
  DdsSolverLink.cpp
  History.cpp
  IqnIlsAcceleration.cpp
  StrongCouplingScheme.cpp
  WeakCouplingScheme.cpp)
target_include_directories(fsi_coupler PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsi_coupler PUBLIC fsi_app Eigen3::Eigen)
add_subdirectory(local)

add_executable(fsi-coupler main.cpp)
target_link_libraries(fsi-coupler PRIVATE fsi_coupler fsi_structure) # structure: the bodies' inertias

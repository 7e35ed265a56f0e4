# fsi_fv: cell-centred finite-volume incompressible flow solver (fluid model "fv").
add_library(fsi_fv STATIC
  Amg.cpp
  BoundaryCondition.cpp
  FvFluidModel.cpp
  FvMatrix.cpp
  FvSettings.cpp
  FvSolver.cpp
  Fvc.cpp
  Fvm.cpp
  GmshReader.cpp
  Gradient.cpp
  LinearSolver.cpp
  Loads.cpp
  Mesh.cpp
  VtkWriter.cpp)
target_include_directories(fsi_fv PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(fsi_fv
  PUBLIC fsi_common Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE SuiteSparse::cholmod ${GMSH_LIBRARY})

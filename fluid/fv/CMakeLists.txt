# fsi_fv: cell-centred finite-volume incompressible flow solver (fluid model "fv").
add_library(fsi_fv STATIC
  Amg.cpp
  FvCheckpoint.cpp
  FvFluidModel.cpp
  FvMatrix.cpp
  FvSettings.cpp
  FvSolver.cpp
  Fvc.cpp
  Fvm.cpp
  Gradient.cpp
  LinearSolver.cpp
  Mesh.cpp
  MeshInput.cpp
  SliverPeeling.cpp
  MeshLoader.cpp
  PointSearch.cpp
  VtkWriter.cpp
  motion/BodyMotion.cpp
  motion/MeshMotionFactory.cpp
  motion/NodeLaplacian.cpp
  motion/RigidMeshMotion.cpp
  motion/SmoothedMeshMotion.cpp
  patch/MovingWallCondition.cpp
  patch/PatchConditionFactory.cpp
  patch/PatchSpec.cpp
  patch/PressureCondition.cpp
  patch/SymmetryCondition.cpp
  patch/VelocityInletCondition.cpp
  patch/WallCondition.cpp
  patch/WindkesselCondition.cpp
  post/FvOutputs.cpp
  post/Loads.cpp
  post/PatchMeans.cpp
  post/PressureDifferences.cpp
  post/Probes.cpp
  remesh/FieldTransfer.cpp
  remesh/Remesher.cpp)
target_include_directories(fsi_fv PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsi_fv
  PUBLIC fsi_common fsi_checkpoint Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE SuiteSparse::cholmod)

# gmsh input: only fsi-mesh and the tests link gmsh (and its geometry libraries); the solver
# process reads what fsi-mesh writes
add_library(fsi_fv_gmsh STATIC GmshReader.cpp)
target_include_directories(fsi_fv_gmsh PUBLIC ${GMSH_INCLUDE_DIR})
target_link_libraries(fsi_fv_gmsh PUBLIC fsi_fv ${GMSH_LIBRARY} OpenMP::OpenMP_CXX)

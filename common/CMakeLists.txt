# fsi_common: configuration, errors, logging, tables and CSV output.
add_library(fsi_common STATIC
  Config.cpp
  CsvWriter.cpp
  FaultInjection.cpp
  LongOperation.cpp
  Log.cpp
  ProcessPhase.cpp
  TimeTable.cpp)
target_include_directories(fsi_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsi_common PRIVATE fsi_toml)

# fsi_checkpoint: binary state encoding, atomic files and the checkpoint folders of a run.
add_library(fsi_checkpoint STATIC
  checkpoint/AtomicFile.cpp
  checkpoint/ByteReader.cpp
  checkpoint/ByteWriter.cpp
  checkpoint/CheckpointPart.cpp
  checkpoint/CheckpointStore.cpp
  checkpoint/Crc32.cpp)
target_include_directories(fsi_checkpoint PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsi_checkpoint PUBLIC fsi_common PRIVATE fsi_toml)

# fsi_transport: the DDS C API behind RAII participants and typed readers/writers.
add_library(fsi_transport STATIC
  transport/Participant.cpp
  transport/PeerMonitor.cpp
  transport/SampleCheck.cpp)
target_include_directories(fsi_transport PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsi_transport PUBLIC fsi_common Threads::Threads PRIVATE fsi_idl CycloneDDS::ddsc)
target_compile_definitions(fsi_transport PRIVATE FSI_DDS_CONFIG_PATH="${FSI_DDS_CONFIG}")

# fsi_app: process plumbing shared by the three programs and the launcher.
add_library(fsi_app STATIC
  app/CommandCheck.cpp
  app/ProcessOptions.cpp
  app/RunOutput.cpp
  app/RunCheckpoint.cpp)
target_include_directories(fsi_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsi_app PUBLIC fsi_transport fsi_checkpoint fsi_common PRIVATE fsi_toml)

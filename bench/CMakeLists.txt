# Benchmarks print tables; they are not tests. Run: <build>/bin/BenchStages
add_executable(BenchStages BenchStages.cxx)
target_include_directories(BenchStages PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(BenchStages PRIVATE
  ArtGallerySubmapCore ArtGallerySubmap::Filters VTK::CommonCore VTK::CommonDataModel)

# Stages 1-3 once each, cold, per-stage wall time and peak: BenchChain skyline <vertices> | holes <holes> [round]
add_executable(BenchChain BenchChain.cxx)
target_include_directories(BenchChain PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(BenchChain PRIVATE
  ArtGallerySubmapCore ArtGallerySubmap::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)

# Against CGAL's convex partitions: BenchPartitions <Data dir> name:element_size ...
add_executable(BenchPartitions BenchPartitions.cxx)
target_include_directories(BenchPartitions PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(BenchPartitions PRIVATE
  ArtGallerySubmapCore ArtGallerySubmap::Filters CGAL::CGAL
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML)

# Stage 4: BenchMesher tfi <quads> | skylines <max vertices>
add_executable(BenchMesher BenchMesher.cxx)
target_include_directories(BenchMesher PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(BenchMesher PRIVATE
  ArtGallerySubmapCore ArtGallerySubmap::Filters VTK::CommonCore VTK::CommonDataModel)

# The interval assignment on many small components: BenchIntervals [components] [repetitions]
add_executable(BenchIntervals BenchIntervals.cxx)
target_include_directories(BenchIntervals PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(BenchIntervals PRIVATE ArtGallerySubmapCore)

# How soon vtkSubmapMesh returns after an abort: BenchAbort [vertices] [element size] [requests]
add_executable(BenchAbort BenchAbort.cxx)
target_include_directories(BenchAbort PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(BenchAbort PRIVATE
  ArtGallerySubmapCore ArtGallerySubmap::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)

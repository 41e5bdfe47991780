# Benchmarks print tables; they are not tests. Run: <build>/bin/BenchStages
add_executable(BenchStages BenchStages.cxx)
target_include_directories(BenchStages PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(BenchStages PRIVATE
  ArtGallerySubmapCore ArtGallerySubmap::Filters VTK::CommonCore VTK::CommonDataModel)

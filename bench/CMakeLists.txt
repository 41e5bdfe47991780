# Benchmarks print tables; they are not tests. Run: <build>/bin/BenchConcavity
add_executable(BenchConcavity BenchConcavity.cxx)
target_include_directories(BenchConcavity PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(BenchConcavity PRIVATE
  ArtGallerySubmapCore ArtGallerySubmap::Filters VTK::CommonCore VTK::CommonDataModel)

# The VTK-free core: plain C++17 (std::thread for stage 2) and CGAL. CGAL headers are included only in .cxx files.
add_library(ArtGallerySubmapCore STATIC
  ChordSelection.cxx
  Concavity.cxx
  FaceBoundary.cxx
  Faces.cxx
  JoinedLoop.cxx
  LoopBridging.cxx
  NotchDiagram.cxx
  PartitionCheck.cxx
  SegmentGrid.cxx
  SegmentTree.cxx
  VirtualEdgeCheck.cxx
  VirtualTopology.cxx
  Wedge.cxx)
target_include_directories(ArtGallerySubmapCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
find_package(Threads REQUIRED)
target_link_libraries(ArtGallerySubmapCore PRIVATE CGAL::CGAL Threads::Threads)
set_target_properties(ArtGallerySubmapCore PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The VTK-free core: plain C++17 (std::thread for stage 2), CGAL and GLPK (stage 4's interval
# assignment). CGAL and GLPK headers are included only in .cxx files.
add_library(ArtGallerySubmapCore STATIC
  ChordSelection.cxx
  ConvexCost.cxx
  Concavity.cxx
  FaceBoundary.cxx
  Faces.cxx
  InputBoundary.cxx
  IntervalAssignment.cxx
  IntervalFlow.cxx
  JoinedLoop.cxx
  LoopBridging.cxx
  NotchDiagram.cxx
  PartitionCheck.cxx
  PatchSplits.cxx
  SegmentGrid.cxx
  SegmentTree.cxx
  SubmapMesher.cxx
  SubmapTopology.cxx
  Transfinite.cxx
  VirtualEdgeCheck.cxx
  VirtualTopology.cxx
  Wedge.cxx)
target_include_directories(ArtGallerySubmapCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
find_package(Threads REQUIRED)
# GLPK (Debian libglpk-dev) solves the interval assignment's mixed-integer programs.
find_library(GLPK_LIBRARY glpk REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
target_include_directories(ArtGallerySubmapCore PRIVATE "${GLPK_INCLUDE_DIR}")
# LEMON (Debian liblemon-dev) solves the interval assignment's network components.
find_library(LEMON_LIBRARY lemon REQUIRED)
find_path(LEMON_INCLUDE_DIR lemon/network_simplex.h REQUIRED)
target_include_directories(ArtGallerySubmapCore PRIVATE "${LEMON_INCLUDE_DIR}")
target_link_libraries(ArtGallerySubmapCore PRIVATE CGAL::CGAL Threads::Threads "${GLPK_LIBRARY}" "${LEMON_LIBRARY}")
set_target_properties(ArtGallerySubmapCore PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The VTK-free core: plain C++17 (std::thread for stage 2), CGAL and GLPK (stage 4's interval
# assignment). CGAL and GLPK headers are included only in .cxx files.
set(ags_core_sources
  ChordSelection.cxx
  ConvexCost.cxx
  Concavity.cxx
  DentDiagram.cxx
  DiagramBuilder.cxx
  DiagramGraph.cxx
  FaceColoring.cxx
  FaceBoundary.cxx
  Faces.cxx
  FrameReading.cxx
  InputBoundary.cxx
  IntervalAssignment.cxx
  IntervalFlow.cxx
  JoinedLoop.cxx
  LoopBridging.cxx
  LoopNesting.cxx
  MeshBoundary.cxx
  MovedBoundary.cxx
  NotchDiagram.cxx
  PartitionCheck.cxx
  PatchSplits.cxx
  RectangleDiagram.cxx
  SegmentGrid.cxx
  SegmentTree.cxx
  StoppedLines.cxx
  SubmapMesher.cxx
  SubmapTopology.cxx
  SubmapVertices.cxx
  Transfinite.cxx
  VirtualEdgeCheck.cxx
  VirtualTopology.cxx
  Wedge.cxx)
find_package(Threads REQUIRED)
# GLPK (Debian libglpk-dev) solves the interval assignment's mixed-integer programs.
find_library(GLPK_LIBRARY glpk REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
# LEMON (Debian liblemon-dev) solves the interval assignment's network components.
find_library(LEMON_LIBRARY lemon REQUIRED)
find_path(LEMON_INCLUDE_DIR lemon/network_simplex.h REQUIRED)

# A static library `name` of the core's sources with their dependencies.
function (ags_add_core_library name)
  add_library(${name} STATIC ${ags_core_sources})
  target_include_directories(${name} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE "${GLPK_INCLUDE_DIR}" "${LEMON_INCLUDE_DIR}")
  target_link_libraries(${name} PRIVATE CGAL::CGAL Threads::Threads "${GLPK_LIBRARY}" "${LEMON_LIBRARY}")
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction ()

ags_add_core_library(ArtGallerySubmapCore)

if (BUILD_TESTING AND AGS_SANITIZE_CORE)
  # The same core under AddressSanitizer and UndefinedBehaviorSanitizer, for the sanitized
  # run of the core tests (Testing/Core): any report stops the run. -O1, as the sanitizers
  # advise: sanitized -O3 takes twice as long to compile (CGAL units: 30 s each).
  ags_add_core_library(ArtGallerySubmapCoreSanitized)
  set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(ArtGallerySubmapCoreSanitized PRIVATE ${sanitizers} -O1)
  target_link_options(ArtGallerySubmapCoreSanitized INTERFACE ${sanitizers})
endif ()

# SPDX-License-Identifier: GPL-3.0-or-later
# GoogleTest unit tests of the VTK-free core (Filters/Core): no VTK, no ParaView.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(CoreTests
  CoreTestShapes.cxx
  TestConcavityMarking.cxx
  TestConvexCost.cxx
  TestFaceBuilding.cxx
  TestInputErrors.cxx
  TestIntervalAssignment.cxx
  TestInvariance.cxx
  TestJoinedLoop.cxx
  TestLoopBridging.cxx
  TestMinimumRectangles.cxx
  TestNotchDiagram.cxx
  TestNotchDiagramThreads.cxx
  TestPartitionCheck.cxx
  TestProgress.cxx
  TestSmoothHoleSplits.cxx
  TestSubmapMesher.cxx
  TestVirtualEdgeCheck.cxx
  TestVirtualTopology.cxx
  TestWedge.cxx)
target_link_libraries(CoreTests PRIVATE ArtGallerySubmapCore GTest::gtest GTest::gtest_main)
# bench/Skyline.h: the benchmarks' skylines, for the thread tests.
target_include_directories(CoreTests PRIVATE "${PROJECT_SOURCE_DIR}/bench")

gtest_discover_tests(CoreTests)

# SPDX-License-Identifier: GPL-3.0-or-later
# GoogleTest unit tests of the VTK-free core (Filters/Core): no VTK, no ParaView.
find_package(GTest REQUIRED)
include(GoogleTest)

set(core_test_sources
  CoreTestShapes.cxx
  TestConcavityMarking.cxx
  TestConvexCost.cxx
  TestDiagramGraph.cxx
  TestFaceColoring.cxx
  TestFaceBuilding.cxx
  TestFrameReading.cxx
  TestGeometry.cxx
  TestInputErrors.cxx
  TestIntervalAssignment.cxx
  TestInvariance.cxx
  TestJoinedLoop.cxx
  TestLoopBridging.cxx
  TestLoopNesting.cxx
  TestMeshBoundary.cxx
  TestMovedBoundary.cxx
  TestMinimumRectangles.cxx
  TestNotchDiagram.cxx
  TestNotchDiagramThreads.cxx
  TestPartitionCheck.cxx
  TestProgress.cxx
  TestSegmentTree.cxx
  TestSmoothHoleSplits.cxx
  TestStoppedLines.cxx
  TestSubmapMesher.cxx
  TestVirtualEdgeCheck.cxx
  TestVirtualTopology.cxx
  TestWedge.cxx)

# The tests, compiled once for both runs below (the sanitized one instruments the core, the
# code under test, not the tests); bench/Skyline.h: the benchmarks' skylines, for the
# thread tests. Only the core's headers: its library is chosen per run.
add_library(CoreTestObjects OBJECT ${core_test_sources})
target_include_directories(CoreTestObjects PRIVATE
  $<TARGET_PROPERTY:ArtGallerySubmapCore,INTERFACE_INCLUDE_DIRECTORIES> "${PROJECT_SOURCE_DIR}/bench")
target_link_libraries(CoreTestObjects PRIVATE GTest::gtest)

# The tests against the core library `core`.
function (ags_add_core_tests name core)
  add_executable(${name} $<TARGET_OBJECTS:CoreTestObjects>)
  target_link_libraries(${name} PRIVATE ${core} GTest::gtest GTest::gtest_main)
endfunction ()

ags_add_core_tests(CoreTests ArtGallerySubmapCore)
gtest_discover_tests(CoreTests)

if (AGS_SANITIZE_CORE)
  # Every core test once more against the core under ASan and UBSan, in one run: a report
  # aborts it (-fno-sanitize-recover), and the expressions catch any that would not.
  ags_add_core_tests(CoreTestsSanitized ArtGallerySubmapCoreSanitized)
  add_test(NAME Core.Sanitized COMMAND CoreTestsSanitized)
  set_tests_properties(Core.Sanitized PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1;UBSAN_OPTIONS=print_stacktrace=1"
    FAIL_REGULAR_EXPRESSION "runtime error:;AddressSanitizer;LeakSanitizer"
    TIMEOUT 900)
endif ()

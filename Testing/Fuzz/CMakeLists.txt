# SPDX-License-Identifier: GPL-3.0-or-later
# The libFuzzer target over the core (FuzzCore.cxx): built by clang in a sub-build of its own
# (Standalone/; the project itself builds with gcc), then run by ctest for a bounded time
# from a seed corpus of the bundled faces (make_seeds.py).
find_program(AGS_CLANGXX clang++)
if (NOT AGS_CLANGXX)
  message(WARNING "clang++ not found (scripts/setup.sh installs it): no fuzz test")
  return()
endif ()

include(ExternalProject)
set(fuzz_build "${CMAKE_CURRENT_BINARY_DIR}/build")
ExternalProject_Add(FuzzCore
  SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Standalone"
  BINARY_DIR "${fuzz_build}"
  CMAKE_ARGS
    "-DCMAKE_CXX_COMPILER=${AGS_CLANGXX}"
    -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
    "-DAGS_CORE_DIR=${PROJECT_SOURCE_DIR}/Filters/Core"
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON)

set(seeds "${CMAKE_CURRENT_BINARY_DIR}/seeds")
set(corpus "${CMAKE_CURRENT_BINARY_DIR}/corpus")
file(MAKE_DIRECTORY "${corpus}")
# The corpus Core.Fuzz grows stays in the build folder for its next run, capped at its newest
# inputs before each (cap_corpus.cmake: libFuzzer replays all of it first): a few local runs
# would otherwise make the test minutes longer. scripts/fuzz.sh's long runs keep a corpus of
# their own.
set(AGS_FUZZ_CORPUS_LIMIT 50 CACHE STRING "Inputs of Core.Fuzz's corpus kept from run to run")
add_test(NAME Core.FuzzCorpusCap
  COMMAND "${CMAKE_COMMAND}" "-DCORPUS=${corpus}" "-DLIMIT=${AGS_FUZZ_CORPUS_LIMIT}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cap_corpus.cmake")
set_tests_properties(Core.FuzzCorpusCap PROPERTIES FIXTURES_SETUP fuzz_seeds)
add_test(NAME Core.FuzzSeeds
  COMMAND ${AGS_PVPYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py" "${PROJECT_SOURCE_DIR}/Data" "${seeds}")
set_tests_properties(Core.FuzzSeeds PROPERTIES FIXTURES_SETUP fuzz_seeds)
# 60 s of fuzzing from the seeds and the regressions with a fixed seed, each input within
# 60 s: the fuzzing build runs some 10 times slower than the plugin's, and an input's
# tangled meshes may smooth for their whole budget (two passes in each of a mesh's three
# makings): SlowRegressions/jagged_side_208_degrees took 1.6 s in the plugin, 18 s here,
# and 36 s with two builds beside it (a timeout at 30 s) before stage 4 cut it; the corpus it grows stays in the build folder
# for the next run, a crashing input beside it. Inverted quads need only be counted by the
# mesh, never fewer than there are (docs/ROBUSTNESS.md, bug 1: stage 4 cuts faces that fold
# at vertices of 190-230 degrees now, but a cut that mends is not proven for every face).
set(regressions "${CMAKE_CURRENT_SOURCE_DIR}/Regressions")
add_test(NAME Core.Fuzz
  COMMAND "${fuzz_build}/FuzzCore" -max_total_time=60 -seed=1 -timeout=60 -rss_limit_mb=2048
          "-artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/" "${corpus}" "${seeds}" "${regressions}")
set_tests_properties(Core.Fuzz PROPERTIES FIXTURES_REQUIRED fuzz_seeds TIMEOUT 300
  ENVIRONMENT "AGS_FUZZ_COUNT_INVERSIONS=1")
# Every input that once crashed or broke an invariant, run once with every invariant checked.
add_test(NAME Core.FuzzRegressions COMMAND "${fuzz_build}/FuzzCore" -runs=0 "${regressions}")
set_tests_properties(Core.FuzzRegressions PROPERTIES TIMEOUT 120)
# ... and those too slow to be Core.Fuzz's seeds (past its 60 s an input at load: faces that
# fold before stage 4 cuts them, whose untangling at halved sizes takes 15-90 s in the fuzzing
# build), run once apart.
add_test(NAME Core.FuzzSlowRegressions COMMAND "${fuzz_build}/FuzzCore" -runs=0
  "${CMAKE_CURRENT_SOURCE_DIR}/SlowRegressions")
set_tests_properties(Core.FuzzSlowRegressions PROPERTIES TIMEOUT 400)
# The reproducers of open bugs must still fail; one that passes is fixed, and goes to
# Regressions/.
file(GLOB known_failures "${CMAKE_CURRENT_SOURCE_DIR}/Known/*")
foreach (input IN LISTS known_failures)
  get_filename_component(name "${input}" NAME)
  add_test(NAME Core.FuzzKnown.${name} COMMAND "${fuzz_build}/FuzzCore" "${input}")
  set_tests_properties(Core.FuzzKnown.${name} PROPERTIES WILL_FAIL TRUE TIMEOUT 60)
endforeach ()

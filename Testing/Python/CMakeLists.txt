# pvpython tests: the Python-wrapped module, and the plugin in paraview.simple.
find_program(AGS_PVPYTHON pvpython REQUIRED)
set(ags_python_env
  "PYTHONPATH=${AGS_PYTHON_DIR}"
  "AGS_PLUGIN=${AGS_PLUGIN_FILE}"
  "AGS_DATA=${PROJECT_SOURCE_DIR}/Data"
  "AGS_BASELINE=${PROJECT_SOURCE_DIR}/Data/Baseline"
  "AGS_TEMP=${PROJECT_BINARY_DIR}/Testing/Temporary")

# A test that runs one script of this folder with pvpython; a traceback or a VTK error
# in its output fails it.
function (ags_add_pvpython_test name script)
  add_test(NAME ${name} COMMAND ${AGS_PVPYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/${script}")
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "${ags_python_env}"
    FAIL_REGULAR_EXPRESSION "ERROR: ;Traceback"
    TIMEOUT 300)
endfunction ()

ags_add_pvpython_test(Python.MarkerFaces test_marker_faces.py)
ags_add_pvpython_test(Python.ParaViewSimple test_paraview_simple.py)
# The image comparison sees a face redrawn in a neighbouring colour.
ags_add_pvpython_test(Python.CompareImages test_compare_images.py)
set_tests_properties(Python.ParaViewSimple PROPERTIES LABELS render)
ags_add_pvpython_test(Python.NotchDiagramFaces test_notch_diagram.py)
ags_add_pvpython_test(Python.MultiloopFaces test_multiloop.py)
ags_add_pvpython_test(Python.VirtualFaces test_virtual_faces.py)
ags_add_pvpython_test(Python.RandomFaces test_random_faces.py)
# 10,000 random faces through the four stages, their batches on one process a core (under two
# minutes beside another test on two cores), every failure either listed as known or new.
add_test(NAME Python.PropertyFaces COMMAND ${AGS_PVPYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/test_property_faces.py"
  --faces 10000 --seed 0 --known "${CMAKE_CURRENT_SOURCE_DIR}/property_known_failures.txt")
set_tests_properties(Python.PropertyFaces PROPERTIES
  ENVIRONMENT "${ags_python_env}"
  FAIL_REGULAR_EXPRESSION "ERROR: ;Traceback;FAIL "
  TIMEOUT 300)
ags_add_pvpython_test(Python.InputOrder test_input_order.py)
ags_add_pvpython_test(Python.PartitionerErrors test_partitioner_errors.py)
ags_add_pvpython_test(Python.Mesher test_mesher.py)
set_tests_properties(Python.Mesher PROPERTIES TIMEOUT 900)
ags_add_pvpython_test(Python.MeshCheck test_meshcheck.py)
ags_add_pvpython_test(Python.MesherErrors test_mesher_errors.py)
ags_add_pvpython_test(Python.MesherSizes test_mesher_sizes.py)
ags_add_pvpython_test(Python.SmoothHoleSplits test_smooth_hole_splits.py)
ags_add_pvpython_test(Python.InputBoundary test_input_boundary.py)
ags_add_pvpython_test(Python.FaceFrames test_face_frames.py)
ags_add_pvpython_test(Python.UserArrays test_user_arrays.py)
ags_add_pvpython_test(Python.SubmapMesh test_submap_mesh.py)
ags_add_pvpython_test(Python.SubmapMeshSimple test_submap_mesh_simple.py)
ags_add_pvpython_test(Python.Abort test_abort.py)

# Two ranks of pvbatch: the empty piece on one rank gives no error, each rank meshes the face
# of its piece, and the ranks together give the serial output (Open MPI needs the two
# variables to run as root, as in CI; a rank that dies leaves the other waiting: TIMEOUT).
find_program(AGS_PVBATCH pvbatch REQUIRED)
find_program(AGS_MPIEXEC mpiexec REQUIRED)
add_test(NAME Python.MpiPieces
  COMMAND ${AGS_MPIEXEC} -n 2 --oversubscribe ${AGS_PVBATCH} --symmetric "${CMAKE_CURRENT_SOURCE_DIR}/mpi_pieces.py")
set_tests_properties(Python.MpiPieces PROPERTIES
  ENVIRONMENT "${ags_python_env};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  FAIL_REGULAR_EXPRESSION "ERROR: ;Traceback;FAIL"
  TIMEOUT 120)

# The pvserver recipe (USER_GUIDE.md): `mpiexec -n 2 pvserver`, a client connects, loads the
# plugin on the server and meshes a face per rank; the fetched mesh equals the serial one.
find_program(AGS_PVSERVER pvserver REQUIRED)
add_test(NAME Python.PvserverRecipe COMMAND ${AGS_PVPYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/pvserver_recipe.py")
set_tests_properties(Python.PvserverRecipe PROPERTIES
  ENVIRONMENT "${ags_python_env};AGS_MPIEXEC=${AGS_MPIEXEC};AGS_PVSERVER=${AGS_PVSERVER};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  FAIL_REGULAR_EXPRESSION "ERROR: ;Traceback;FAIL"
  TIMEOUT 180)

# The benchmark against Gmsh on two faces, once each: it runs, Gmsh meshes both ways and
# nothing fails (its numbers are for bench/, not judged here).
add_test(NAME Bench.CompareGmsh COMMAND ${AGS_PVPYTHON} "${PROJECT_SOURCE_DIR}/bench/compare_gmsh.py"
  --faces l_shape,l_fillet --repeat 1 --no-crash-check)
set_tests_properties(Bench.CompareGmsh PROPERTIES
  ENVIRONMENT "${ags_python_env}"
  PASS_REGULAR_EXPRESSION "Totals: .*ours"
  FAIL_REGULAR_EXPRESSION "Failures:;Traceback"
  TIMEOUT 300)

# examples/: the exports read back (meshio, ParaView's readers, Gmsh), and the element-size
# sweep writes its plot.
ags_add_pvpython_test(Python.Exports test_exports.py)
add_test(NAME Examples.SweepElementSize COMMAND ${AGS_PVPYTHON} "${PROJECT_SOURCE_DIR}/examples/sweep_element_size.py"
  "${PROJECT_SOURCE_DIR}/Data/l_fillet.vtp" "${PROJECT_BINARY_DIR}/Testing/Temporary/sweep_l_fillet.png" --sizes 6,12)
set_tests_properties(Examples.SweepElementSize PROPERTIES
  ENVIRONMENT "${ags_python_env}"
  PASS_REGULAR_EXPRESSION "wrote .*sweep_l_fillet.png"
  FAIL_REGULAR_EXPRESSION "Traceback;ERROR: "
  TIMEOUT 120)
# The README's main command's script on a bundled face: every stage written, the mesh's
# quality summary printed (the mesh of l_shape: 72 quads, all within 5 degrees).
add_test(NAME Scripts.RunFace COMMAND ${AGS_PVPYTHON} "${PROJECT_SOURCE_DIR}/scripts/run_face.py" "${AGS_PLUGIN_FILE}"
  "${PROJECT_SOURCE_DIR}/Data/l_shape.vtp" 5 "${PROJECT_BINARY_DIR}/Testing/Temporary")
set_tests_properties(Scripts.RunFace PROPERTIES
  ENVIRONMENT "${ags_python_env}"
  PASS_REGULAR_EXPRESSION "l_shape mesh: 72 quads, min scaled Jacobian 1.000, 100.0 % .*wrote .*l_shape_mesh.png"
  FAIL_REGULAR_EXPRESSION "Traceback;ERROR: "
  LABELS render
  TIMEOUT 120)
# The documentation's pictures can be drawn (into the test's folder, not docs/images).
file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/Testing/Temporary/docs_images")
add_test(NAME Scripts.DocsImages COMMAND ${AGS_PVPYTHON} "${PROJECT_SOURCE_DIR}/scripts/docs_images.py" "${AGS_PLUGIN_FILE}"
  "${PROJECT_BINARY_DIR}/Testing/Temporary/docs_images")
set_tests_properties(Scripts.DocsImages PROPERTIES
  ENVIRONMENT "${ags_python_env}"
  PASS_REGULAR_EXPRESSION "wrote .*mesh_plus_anisotropic.png"
  FAIL_REGULAR_EXPRESSION "Traceback;ERROR: "
  LABELS render
  TIMEOUT 180)
# examples/four_stages.pvsm: loaded as a user would, compared with its baseline.
ags_add_pvpython_test(Examples.FourStagesState test_four_stages_state.py)
set_tests_properties(Examples.FourStagesState PROPERTIES LABELS render)
# docs/USER_GUIDE.md's tables of parameters and arrays are the code's (regenerate them with
# pvpython scripts/user_guide_tables.py --write).
add_test(NAME Docs.UserGuideTables COMMAND ${AGS_PVPYTHON} "${PROJECT_SOURCE_DIR}/scripts/user_guide_tables.py" --check)
set_tests_properties(Docs.UserGuideTables PROPERTIES
  ENVIRONMENT "${ags_python_env}"
  PASS_REGULAR_EXPRESSION "up to date"
  FAIL_REGULAR_EXPRESSION "ERROR: ;Traceback"
  TIMEOUT 60)
ags_add_pvpython_test(Python.MesherThreads test_mesher_threads.py)
ags_add_pvpython_test(Python.MesherInverted test_mesher_inverted.py)

# pvpython tests: the Python-wrapped module and the plugin in paraview.simple.
find_program(AGS_PVPYTHON pvpython REQUIRED)
set(ags_python_env
  "PYTHONPATH=${AGS_PYTHON_DIR}"
  "AGS_PLUGIN=${AGS_PLUGIN_FILE}"
  "AGS_DATA=${PROJECT_SOURCE_DIR}/Data"
  "AGS_BASELINE=${PROJECT_SOURCE_DIR}/Data/Baseline"
  "AGS_TEMP=${PROJECT_BINARY_DIR}/Testing/Temporary")

add_test(NAME Python.MarkerFaces
  COMMAND ${AGS_PVPYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/test_marker_faces.py")
add_test(NAME Python.ParaViewSimple
  COMMAND ${AGS_PVPYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/test_paraview_simple.py")
set_tests_properties(Python.MarkerFaces Python.ParaViewSimple PROPERTIES
  ENVIRONMENT "${ags_python_env}"
  FAIL_REGULAR_EXPRESSION "ERROR: ;Traceback"
  TIMEOUT 300)
set_tests_properties(Python.ParaViewSimple PROPERTIES LABELS render)

# vtkNotchDiagramBuilder (stage 2) on every bundled face.
add_test(NAME Python.NotchDiagramFaces
  COMMAND ${AGS_PVPYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/test_notch_diagram.py")
set_tests_properties(Python.NotchDiagramFaces PROPERTIES
  ENVIRONMENT "${ags_python_env}"
  FAIL_REGULAR_EXPRESSION "ERROR: ;Traceback"
  TIMEOUT 300)

add_test(NAME Python.MultiloopFaces
  COMMAND ${AGS_PVPYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/test_multiloop.py")
set_tests_properties(Python.MultiloopFaces PROPERTIES
  ENVIRONMENT "${ags_python_env}"
  FAIL_REGULAR_EXPRESSION "ERROR: ;Traceback"
  TIMEOUT 300)

add_test(NAME Python.VirtualFaces
  COMMAND ${AGS_PVPYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/test_virtual_faces.py")
set_tests_properties(Python.VirtualFaces PROPERTIES
  ENVIRONMENT "${ags_python_env}"
  FAIL_REGULAR_EXPRESSION "ERROR: ;Traceback"
  TIMEOUT 300)

add_test(NAME Python.RandomFaces
  COMMAND ${AGS_PVPYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/test_random_faces.py")
set_tests_properties(Python.RandomFaces PROPERTIES
  ENVIRONMENT "${ags_python_env}"
  FAIL_REGULAR_EXPRESSION "ERROR: ;Traceback"
  TIMEOUT 300)

add_test(NAME Python.PartitionerErrors
  COMMAND ${AGS_PVPYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/test_partitioner_errors.py")
set_tests_properties(Python.PartitionerErrors PROPERTIES
  ENVIRONMENT "${ags_python_env}"
  FAIL_REGULAR_EXPRESSION "ERROR: ;Traceback"
  TIMEOUT 300)

# SPDX-License-Identifier: GPL-3.0-or-later
# Tests in the real ParaView application (the GUI under the test run's X server): the
# plugin auto-loaded as a user's ParaView loads it, Submap Mesh on a bundled face, and the
# state file of the four stages loaded; each screenshot of the GUI's views against its
# baseline.
find_program(AGS_PARAVIEW paraview REQUIRED)
get_filename_component(ags_plugin_dir "${AGS_PLUGIN_FILE}" DIRECTORY)

function (ags_add_gui_test name script)
  set(screenshot "${PROJECT_BINARY_DIR}/Testing/Temporary/${name}.png")
  add_test(NAME ${name}
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_gui.sh" "${ags_plugin_dir}" "${CMAKE_CURRENT_SOURCE_DIR}/${script}"
      "${screenshot}" "${PROJECT_SOURCE_DIR}/Data/Baseline/${name}.png" 150)
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${AGS_PYTHON_DIR};AGS_DATA=${PROJECT_SOURCE_DIR}/Data;AGS_STATE=${PROJECT_SOURCE_DIR}/examples/four_stages.pvsm"
    FAIL_REGULAR_EXPRESSION "ERROR: ;Traceback"
    LABELS render
    TIMEOUT 200)
endfunction ()

ags_add_gui_test(Gui_SubmapMesh gui_submap_mesh.py)
ags_add_gui_test(Gui_FourStagesState gui_four_stages_state.py)

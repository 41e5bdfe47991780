# SPDX-License-Identifier: GPL-3.0-or-later
# Tests in the real ParaView application (the GUI under the test run's X server): the
# plugin auto-loaded as a user's ParaView loads it, Submap Mesh on a bundled face, the state
# file of the four stages loaded, and Submap Mesh applied from the Filters menu by
# ParaView's own test playback; each screenshot of the GUI's views against its baseline.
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

# The menu path: ParaView's Qt test playback (--test-script) clicks Filters > Submap Mesh
# and Apply; ParaView itself compares its view with the baseline (--test-baseline) and exits
# non-zero on a difference. Settings of its own, as in run_gui.sh: no welcome dialog.
set(ags_gui_config "${PROJECT_BINARY_DIR}/Testing/Temporary/gui_config")
file(WRITE "${ags_gui_config}/ParaView/ParaView5.11.0.ini" "[General]\nGeneralSettings.ShowWelcomeDialog=false\n")
add_test(NAME Gui_MenuPath
  COMMAND ${AGS_PARAVIEW} "--script=${CMAKE_CURRENT_SOURCE_DIR}/gui_menu_path_open.py"
    "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/gui_menu_path.xml"
    "--test-baseline=${PROJECT_SOURCE_DIR}/Data/Baseline/Gui_MenuPath.png"
    "--test-directory=${PROJECT_BINARY_DIR}/Testing/Temporary" --exit)
set_tests_properties(Gui_MenuPath PROPERTIES
  ENVIRONMENT "PYTHONPATH=${AGS_PYTHON_DIR};AGS_DATA=${PROJECT_SOURCE_DIR}/Data;PV_PLUGIN_PATH=${ags_plugin_dir};XDG_CONFIG_HOME=${ags_gui_config}"
  FAIL_REGULAR_EXPRESSION "ERROR: ;Traceback;critical: "
  LABELS render
  TIMEOUT 200)

# C++ VTK tests: image regressions, data regressions against baseline .vtp, bad input.
set(ags_data "${PROJECT_SOURCE_DIR}/Data")
set(ags_baseline "${PROJECT_SOURCE_DIR}/Data/Baseline")
set(ags_temp "${PROJECT_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${ags_temp}")

foreach (test_name IN ITEMS TestConcavityMarkerImage TestStageBaseline TestConcavityMarkerErrors
    TestNotchDiagramImage TestNotchDiagramErrors TestVirtualFacesImage TestSubmapMeshImage
    TestReportingErrors TestReportingWhileWaiting)
  add_executable(${test_name} ${test_name}.cxx)
  target_link_libraries(${test_name} PRIVATE
    ArtGallerySubmap::Filters
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML VTK::IOImage
    VTK::FiltersCore VTK::FiltersExtraction VTK::FiltersSources
    VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::TestingRendering)
  vtk_module_autoinit(TARGETS ${test_name} MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
endforeach ()

# An unexpected "ERROR:" from VTK fails a test even when it exits 0.
set(ags_vtk_error_regex "ERROR: ;vtkDebugLeaks has found")

add_test(NAME ConcavityMarker.Errors COMMAND TestConcavityMarkerErrors)
set_tests_properties(ConcavityMarker.Errors PROPERTIES FAIL_REGULAR_EXPRESSION "${ags_vtk_error_regex}")

# The adapters' error convention: every exception one message and an empty output.
add_test(NAME Adapters.ReportingErrors COMMAND TestReportingErrors)
set_tests_properties(Adapters.ReportingErrors PROPERTIES FAIL_REGULAR_EXPRESSION "${ags_vtk_error_regex}")

# The calling thread, out of faces, goes on sending progress events (where a GUI sees its
# Cancel) while another thread meshes its face.
add_test(NAME Adapters.ReportingWhileWaiting COMMAND TestReportingWhileWaiting)
set_tests_properties(Adapters.ReportingWhileWaiting PROPERTIES TIMEOUT 60)

# Images: a face with a fillet and a slanted edge, one with holes, one virtual vertex.
foreach (face_size IN ITEMS "bracket_fillet:4" "plate_two_slots:5" "l_fillet:12")
  string(REPLACE ":" ";" pair "${face_size}")
  list(GET pair 0 face)
  list(GET pair 1 size)
  add_test(NAME ConcavityMarker.Image.${face}
    COMMAND TestConcavityMarkerImage "${ags_data}/${face}.vtp" ${size}
            -T "${ags_temp}" -V "${ags_baseline}/ConcavityMarker_${face}.png")
  set_tests_properties(ConcavityMarker.Image.${face} PROPERTIES FAIL_REGULAR_EXPRESSION "${ags_vtk_error_regex}" LABELS render)
endforeach ()

# Data regressions on every bundled face, at faces.json's element size: stages 1, 2 and 3.
foreach (face_size IN ITEMS
    "l_shape:5" "t_shape:5" "u_shape:5" "plus:5" "h_shape:5" "staircase_5:5" "ortho_mixed:5"
    "comb_6:5" "bracket_fillet:4" "l_fillet:12" "plate_circle_hole:5" "plate_two_slots:5"
    "v_notch:5" "arrow:5" "near_mirror:5" "skyline_200:10" "real_building_earcut:4"
    "real_rooms_star_cgal:1" "real_gmsh_t4_face:0.01")
  string(REPLACE ":" ";" pair "${face_size}")
  list(GET pair 0 face)
  list(GET pair 1 size)
  add_test(NAME ConcavityMarker.Baseline.${face}
    COMMAND TestStageBaseline "${ags_data}/${face}.vtp" ${size}
            "${ags_baseline}/ConcavityMarker_${face}.vtp" "${ags_temp}")
  # Stages 2 and 3 with their defaults (the notch diagram) on the same face.
  add_test(NAME NotchDiagram.Baseline.${face}
    COMMAND TestStageBaseline "${ags_data}/${face}.vtp" ${size}
            "${ags_baseline}/NotchDiagram_${face}.vtp" "${ags_temp}" diagram)
  add_test(NAME VirtualFaces.Baseline.${face}
    COMMAND TestStageBaseline "${ags_data}/${face}.vtp" ${size}
            "${ags_baseline}/VirtualFaces_${face}.vtp" "${ags_temp}" partition)
  set_tests_properties(ConcavityMarker.Baseline.${face} NotchDiagram.Baseline.${face}
    VirtualFaces.Baseline.${face} PROPERTIES FAIL_REGULAR_EXPRESSION "${ags_vtk_error_regex}")
endforeach ()

# Notch diagrams of three faces and one dent diagram, for the paper's comparison.
foreach (case IN ITEMS "near_mirror:5:notch" "comb_6:5:notch" "plate_two_slots:5:notch"
    "plate_circle_hole:5:notch"
    "bracket_fillet:8:notch" "staircase_5:5:dent")
  string(REPLACE ":" ";" fields "${case}")
  list(GET fields 0 face)
  list(GET fields 1 size)
  list(GET fields 2 type)
  add_test(NAME NotchDiagram.Image.${face}.${type}
    COMMAND TestNotchDiagramImage "${ags_data}/${face}.vtp" ${size} ${type}
            -T "${ags_temp}" -V "${ags_baseline}/NotchDiagram_${face}_${type}.png")
  set_tests_properties(NotchDiagram.Image.${face}.${type} PROPERTIES
    FAIL_REGULAR_EXPRESSION "${ags_vtk_error_regex}" LABELS render)
endforeach ()

# Bad input to vtkNotchDiagramBuilder, and its parameters' ranges and PrintSelf.
add_test(NAME NotchDiagram.Errors COMMAND TestNotchDiagramErrors)
set_tests_properties(NotchDiagram.Errors PROPERTIES FAIL_REGULAR_EXPRESSION "${ags_vtk_error_regex}")

# Virtual faces of four faces, two with holes.
foreach (face_size IN ITEMS "ortho_mixed:5" "comb_6:5" "plate_circle_hole:5" "plate_two_slots:5")
  string(REPLACE ":" ";" pair "${face_size}")
  list(GET pair 0 face)
  list(GET pair 1 size)
  add_test(NAME VirtualFaces.Image.${face}
    COMMAND TestVirtualFacesImage "${ags_data}/${face}.vtp" ${size}
            -T "${ags_temp}" -V "${ags_baseline}/VirtualFaces_${face}.png")
  set_tests_properties(VirtualFaces.Image.${face} PROPERTIES
    FAIL_REGULAR_EXPRESSION "${ags_vtk_error_regex}" LABELS render)
endforeach ()

# Meshes of four faces: one with a hole, one with a fillet, one anisotropic (TargetSize on
# four segments of plus, each in a chain of maps of its own), and skyline_200.
foreach (case IN ITEMS "plate_circle_hole:5:" "bracket_fillet:4:" "plus:5:0=2,2=4,8=2.5,9=1.25"
    "skyline_200:10:")
  string(REPLACE ":" ";" fields "${case}")
  list(GET fields 0 face)
  list(GET fields 1 size)
  list(LENGTH fields count)
  set(sizes "")
  set(suffix "")
  if (count GREATER 2)
    list(GET fields 2 sizes)
  endif ()
  if (sizes)
    set(suffix "_anisotropic")
  endif ()
  add_test(NAME SubmapMesh.Image.${face}${suffix}
    COMMAND TestSubmapMeshImage "${ags_data}/${face}.vtp" ${size} ${sizes}
            -T "${ags_temp}" -V "${ags_baseline}/SubmapMesh_${face}${suffix}.png")
  set_tests_properties(SubmapMesh.Image.${face}${suffix} PROPERTIES
    FAIL_REGULAR_EXPRESSION "${ags_vtk_error_regex}" LABELS render)
endforeach ()

# Data regression of one mesh: plate_two_slots (holes, rectilinear) through all four stages.
add_test(NAME SubmapMesh.Baseline.plate_two_slots
  COMMAND TestStageBaseline "${ags_data}/plate_two_slots.vtp" 5
          "${ags_baseline}/SubmapMesh_plate_two_slots.vtp" "${ags_temp}" mesh)
set_tests_properties(SubmapMesh.Baseline.plate_two_slots PROPERTIES FAIL_REGULAR_EXPRESSION "${ags_vtk_error_regex}")

# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(ArtGallerySubmap VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")

# CTest before CGAL: CGAL's CGAL_add_test.cmake would otherwise turn BUILD_TESTING off.
include(CTest)
option(AGS_SANITIZE_CORE "Also build and run the core tests under ASan and UBSan (gcc or clang)" ON)

# Name components: a bare find_package(ParaView) searches every third-party dependency.
find_package(ParaView 5.11 REQUIRED
  COMPONENTS RemotingCore RemotingClientServerStream WrapClientServer ProcessXML)
find_package(VTK REQUIRED
  COMPONENTS CommonCore CommonDataModel CommonExecutionModel FiltersCore FiltersExtraction FiltersVerdict ParallelCore
             FiltersSources IOXML Python WrapPython
             RenderingCore RenderingOpenGL2 InteractionStyle TestingRendering)
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development)
find_package(CGAL 5.5 REQUIRED)

add_subdirectory(Filters/Core)

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS ${plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins")

# `from artgallerysubmap import vtkConcavityMarker` with <build>/python on PYTHONPATH.
vtk_module_wrap_python(
  MODULES ArtGallerySubmap::Filters
  PYTHON_PACKAGE artgallerysubmap
  MODULE_DESTINATION python
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF
  TARGET ArtGallerySubmap::Python)
configure_file(python/__init__.py "${PROJECT_BINARY_DIR}/python/artgallerysubmap/__init__.py" COPYONLY)

set(AGS_PLUGIN_FILE
  "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-5.11/plugins/ArtGallerySubmap/ArtGallerySubmap.so")
set(AGS_PYTHON_DIR "${PROJECT_BINARY_DIR}/python")

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
add_subdirectory(bench)

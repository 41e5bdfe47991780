# The plugin: the filters' module, their server-manager XML, and an initializer that gives
# virtual faces a categorical colour map by default (XML hints cannot choose colour maps).
paraview_add_plugin(ArtGallerySubmap
  VERSION "${PROJECT_VERSION}"
  MODULES ArtGallerySubmap::Filters
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  SERVER_MANAGER_XML "${PROJECT_SOURCE_DIR}/xml/ArtGallerySubmap.xml"
  SOURCES AgsColorDefaults.cxx
  INITIALIZERS AgsRegisterColorDefaults
  EXTRA_INCLUDES AgsColorDefaults.h
  XML_DOCUMENTATION OFF)
# vtkSMSettings: the target comes with the components named in the top CMakeLists.txt
# (naming RemotingServerManager itself would require double-conversion and more -dev packages).
target_link_libraries(ArtGallerySubmap PRIVATE ParaView::RemotingServerManager)

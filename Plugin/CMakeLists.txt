paraview_add_plugin(ArtGallerySubmap
  VERSION "${PROJECT_VERSION}"
  MODULES ArtGallerySubmap::Filters
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  SERVER_MANAGER_XML "${PROJECT_SOURCE_DIR}/xml/ArtGallerySubmap.xml"
  XML_DOCUMENTATION OFF)

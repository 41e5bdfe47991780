set(classes
  vtkConcavityMarker)

vtk_module_add_module(ArtGallerySubmap::Filters
  CLASSES ${classes})
vtk_module_link(ArtGallerySubmap::Filters
  PRIVATE ArtGallerySubmapCore)

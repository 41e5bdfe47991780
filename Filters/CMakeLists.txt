set(classes
  vtkConcavityMarker
  vtkNotchDiagramBuilder
  vtkVirtualFacePartitioner
  vtkSubmapTFIMesher
  vtkSubmapMesh)

vtk_module_add_module(ArtGallerySubmap::Filters
  CLASSES ${classes}
  SOURCES AgsUserArrays.cxx
  PRIVATE_HEADERS AgsUserArrays.h AgsVtkHelpers.h)
vtk_module_link(ArtGallerySubmap::Filters
  PRIVATE ArtGallerySubmapCore)

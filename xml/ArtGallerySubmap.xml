<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ConcavityMarker" class="vtkConcavityMarker" label="Concavity Marker">
      <Documentation
        long_help="Discretizes planar face boundaries and marks reflex vertices, real and virtual (Art Gallery submap meshing, stage 1)."
        short_help="Mark reflex vertices of planar faces.">
        Input: one or more planar faces given as closed polylines or polygon cells, in any
        plane; holes are found by containment, or by a FaceId cell array. Each loop is
        discretized at DetectionSizeFactor x ElementSize keeping every corner, and every
        node whose interior angle (on the face side) exceeds 270 - AngleTolerance degrees is
        reflex. On smooth concave bends each run of such nodes gives one virtual reflex
        vertex. Output: the loops as closed polylines (outer counter-clockwise, holes
        clockwise) with point arrays VertexKind (0 boundary node, 1 corner, 2 reflex,
        3 virtual reflex), InteriorAngle, LoopId, FaceId, vertex cells on corners and reflex
        vertices, and field data with the parameters and the counts (ReflexCount, ...).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Planar faces as closed polylines or polygon cells.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="ElementSize" command="SetElementSize"
                            number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>
          Target element size of the mesh, in model units. Boundary features much smaller
          than it are ignored. Must be positive.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DetectionSizeFactor" command="SetDetectionSizeFactor"
                            number_of_elements="1" default_values="0.7">
        <DoubleRangeDomain name="range" min="0.05" max="1.0"/>
        <Documentation>
          Detection spacing as a fraction of ElementSize (the paper uses 0.7).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AngleTolerance" command="SetAngleTolerance"
                            number_of_elements="1" default_values="60.0">
        <DoubleRangeDomain name="range" min="0.0" max="89.0"/>
        <Documentation>
          Angular tolerance theta in degrees: a node is reflex when its interior angle
          exceeds 270 - theta (the paper uses 60).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle"
                            number_of_elements="1" default_values="30.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="179.0"/>
        <Documentation>
          An input point is a corner (geometric vertex) when the boundary turns there by
          more than this angle in degrees; points between corners sample one curve.
        </Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="MaximumNodeCount" command="SetMaximumNodeCount"
                            number_of_elements="1" default_values="10000000"
                            panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>
          Largest number of detection nodes the filter creates; a smaller ElementSize is
          reported as an error instead of exhausting memory.
        </Documentation>
      </IdTypeVectorProperty>
      <Hints>
        <ShowInMenu category="Art Gallery Submap"/>
        <RepresentationType view="RenderView" type="Surface"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

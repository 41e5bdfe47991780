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
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>
          Threads for the faces of the input, one face each; 0 (the default) uses one per
          core. The output does not depend on it.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Art Gallery Submap"/>
        <RepresentationType view="RenderView" type="Surface"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="NotchDiagramBuilder" class="vtkNotchDiagramBuilder" label="Notch Diagram Builder">
      <Documentation
        long_help="Links every reflex vertex to the far end of its split line (Art Gallery submap meshing, stage 2), or builds the dent diagram for comparison."
        short_help="Build the notch diagram of marked faces.">
        Input: the output of the Concavity Marker. For every reflex vertex, real or virtual,
        candidate split lines are the orthogonal projections to boundary edges, lines to edge
        end vertices and to boundary nodes near a projection, and lines to other reflex
        vertices; a candidate is admissible when it stays inside the face, crosses no
        boundary and leaves no angle above 180 + SplitAngleTolerance degrees at the reflex
        vertex. The smallest split-line factor W = AngleWeight * sum |cos a_i| + LengthWeight
        * l / l_c (paper eqn 5) wins; one line between two reflex vertices replaces their two
        lines when it is cheaper (eqn 6). Pair vertices keep MinEdgeEndDistance from edge ends
        and stay off frozen edges (cell data Frozen on the loops). Output: the loops with the
        pair vertices (VertexKind 4), split lines as line cells with EdgeKind 1 and their
        SplitLineFactor, and field data ReflexCount, SplitLineCount and PartCount.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The output of the Concavity Marker.</Documentation>
      </InputProperty>
      <IntVectorProperty name="DiagramType" command="SetDiagramType"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Notch"/>
          <Entry value="1" text="Dent"/>
          <Entry value="2" text="Minimum Rectangles"/>
        </EnumerationDomain>
        <Documentation>
          Notch: orthogonal projections refined by the split-line factor (the method).
          Dent: both edges at each reflex vertex extended until they meet the boundary or an
          earlier extension, for comparison (paper 4.2).
          Minimum Rectangles: the fewest rectangles a rectilinear face can be cut into (a
          largest set of non-meeting chords between aligned reflex vertices, by bipartite
          matching, then one cut per reflex vertex left), as a reference; other faces are
          refused with an error.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SplitAngleTolerance" command="SetSplitAngleTolerance"
                            number_of_elements="1" default_values="5.0">
        <DoubleRangeDomain name="range" min="0.0" max="89.0"/>
        <Documentation>
          A split line resolves a reflex vertex when both angles it leaves there are at most
          180 + this many degrees, so that the parts are convex within it.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AngleWeight" command="SetAngleWeight"
                            number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0.0" max="10.0"/>
        <Documentation>
          W_a of eqn 5: the weight of each |cos| of the four angles a split line makes with
          the boundary edges at its ends (the paper uses 0.1 to 0.9, 0.25 in its examples).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LengthWeight" command="SetLengthWeight"
                            number_of_elements="1" default_values="2.0">
        <DoubleRangeDomain name="range" min="0.0" max="100.0"/>
        <Documentation>
          W_l of eqn 5: the weight of the split line's length relative to the diagonal of the
          face's bounding box (the paper uses 1 to 5, 2 in its examples).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinEdgeEndDistance" command="SetMinEdgeEndDistance"
                            number_of_elements="1" default_values="-1.0">
        <DoubleRangeDomain name="range" min="-1.0"/>
        <Documentation>
          Smallest distance of a pair vertex to an end of its edge, in model units; a
          negative value means the input's ElementSize (paper Fig. 13).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ShowCandidates" command="SetShowCandidates"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Also output the admissible candidates that lost, as line cells with EdgeKind 3 and
          their split-line factor.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShowJoinedLoop" command="SetShowJoinedLoop"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Also output each face's joined loop (EdgeKind 4, notch diagram only): the outer
          loop with a detour into every hole along a bridge or split line that joins it,
          walked there and back (paper 5.5).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothHoleSplits" command="SetSmoothHoleSplits"
                         number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="0" max="16"/>
        <Documentation>
          Virtual reflex vertices put on each smooth (corner-free) hole, and on each hole
          with no reflex corner, along the face's principal directions, so that its split
          lines run along them (the paper splits circular holes in four); 0 leaves such
          holes as they are.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>
          Threads for the faces of the input, one face each, or for a single face's search
          from its reflex vertices (a face of fewer than a few hundred reflex vertices uses
          one); 0 (the default) uses one per core. The output does not depend on it.
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="FrozenEdges" command="AddFrozenEdge"
                            clean_command="RemoveAllFrozenEdges" repeat_command="1"
                            number_of_elements_per_command="2" use_index="0"
                            number_of_elements="0" panel_visibility="advanced">
        <Documentation>
          Edges that must receive no pair vertex, as pairs (LoopId, edge), edges counted from
          the loop's first vertex in the Concavity Marker's output, in loop order.
        </Documentation>
      </IdTypeVectorProperty>
      <Hints>
        <ShowInMenu category="Art Gallery Submap"/>
        <RepresentationType view="RenderView" type="Surface"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="VirtualFacePartitioner" class="vtkVirtualFacePartitioner" label="Virtual Face Partitioner">
      <Documentation
        long_help="Cuts faces into virtual faces along their notch diagram, by the edge walk of the paper's Algorithm II (Art Gallery submap meshing, stage 3)."
        short_help="Partition faces into virtual faces.">
        Input: the output of the Notch Diagram Builder. The virtual topology has the
        boundary nodes and pair vertices as vertices, the boundary pieces as sub-edges (used
        once, from the face side), the split lines and bridges as virtual edges (used once
        from each side), and an interior vertex where two virtual edges cross. Output: one
        polygon per virtual face, sharing points along virtual edges, with cell data
        VirtualFaceId, VirtualFaceColor (a few colours, neighbours differing: what the output is
        coloured by), LogicalSides, IsConvex, Area and FaceId, and field data
        VirtualFaceCount, ReflexCount, LowerBound (r/2 + 1) and UpperBound (r + 1).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The output of the Notch Diagram Builder.</Documentation>
      </InputProperty>
      <IntVectorProperty name="ShowVirtualEdges" command="SetShowVirtualEdges"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Also output the split lines and bridges as line cells.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VerifyPartition" command="SetVerifyPartition"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Check every face's virtual faces by exact predicates before output: simple,
          counter-clockwise, tiling the face with no overlap, every boundary sub-edge in one
          and every virtual edge in two. A partition that fails is an error.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VerifyEveryPair" command="SetVerifyEveryPair"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state"
                                   property="VerifyPartition" value="1"/>
        </Hints>
        <Documentation>
          With Verify Partition, also run the exact overlap test on every pair of virtual
          faces whose bounding boxes meet. The other checks already prove that no two simple
          virtual faces overlap, so by default the test runs only for virtual faces that walk
          a bridge both ways; this gives the direct evidence, at some cost in time.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>
          Threads for the faces of the input, each face walked and checked whole on one, or
          for a single face's walk (the order of the edges around each vertex and the faces'
          angles) and check (each virtual face's own tests); a face of fewer than some 40,000
          to 65,000 vertices uses one; 0 (the default) uses one per core. The output does not
          depend on it.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Art Gallery Submap"/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="SubmapTFIMesher" class="vtkSubmapTFIMesher" label="Submap TFI Mesher">
      <Documentation
        long_help="Meshes the virtual faces with conforming quads: each a map (or a polygon primitive) filled by transfinite interpolation, with element counts that agree across every shared edge (Art Gallery submap meshing, stage 4)."
        short_help="Quad-mesh the virtual faces by transfinite interpolation.">
        Input: the output of the Virtual Face Partitioner. Each virtual face's corners are
        picked by the cell angles they lead to: four make a map; a triangle, or a face that a
        map would fold, becomes a polygon primitive (a centre node with one map per corner).
        One integer interval assignment over all edges (opposite sides of each map equal,
        every count at least 1, close to length over element size) is solved exactly (network
        flows for chains of maps, GLPK for the rest). Output: quads sharing points across
        virtual faces, with cell data VirtualFaceId, VirtualFaceColor (its virtual face's
        colour, what the output is coloured by), FaceId and Smoothed, point data OnBoundary and VertexKind, and field data with the
        count of every edge and the quality summary (MinScaledJacobian, OrthogonalQuadPercent,
        IrregularNodeCount, InvertedQuadCount); the scaled Jacobian is measured against the
        face's normal, so that a quad turned over reads as negative.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The output of the Virtual Face Partitioner.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="ElementSize" command="SetElementSize"
                            number_of_elements="1" default_values="-1">
        <Documentation>
          The target element size; 0 or less uses the size the Concavity Marker ran with
          (the input's ElementSize field value); NaN is an error.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmoothingThreshold" command="SetSmoothingThreshold"
                            number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          A patch whose smallest scaled Jacobian after transfinite interpolation is below this
          has its interior nodes smoothed (cells marked in Smoothed); 0 smooths only inverted
          cells.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingIterations" command="SetSmoothingIterations"
                         number_of_elements="1" default_values="100" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>The most sweeps of the smoother over one patch.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="MaximumNodeCount" command="SetMaximumNodeCount"
                            number_of_elements="1" default_values="50000000"
                            panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="2147483647"/>
        <Documentation>
          Largest number of mesh nodes the filter creates; a smaller element size is
          reported as an error before any node is allocated, instead of exhausting memory.
        </Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>
          Threads for the faces of the input, each face meshed whole on one; 0 (the default)
          uses one per core, and never more threads than faces. The output does not depend
          on it.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeQuality" command="SetComputeQuality"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Compute the quality summary of the field data (MinScaledJacobian,
          OrthogonalQuadPercent): every quad's scaled Jacobian against its face's normal.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputBoundaryEdges" command="SetOutputBoundaryEdges"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Also output the mesh's boundary edges as line cells, before the quads, each with
          the input's own cell arrays of the input edge it lies on (a boundary tag for a
          solver's boundary conditions).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VerifyPartition" command="SetVerifyPartition"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Check each face's virtual faces by exact predicates before meshing them: a
          partition given or edited by hand may not conform, overlap, or not be simple; and,
          with the input boundary stage 1 recorded, that they cover the area the face's loops
          enclose (no virtual face left out). Turn it off only for the output of a Virtual
          Face Partitioner that checked it.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Art Gallery Submap"/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="SubmapMesh" class="vtkSubmapMesh" label="Submap Mesh">
      <Documentation
        long_help="Meshes planar faces with conforming quads in one step: the four Art Gallery submap stages (Concavity Marker, Notch Diagram Builder, Virtual Face Partitioner, Submap TFI Mesher) run inside."
        short_help="Quad-mesh planar faces in one step.">
        Input: planar faces as closed polylines or polygon cells, as for the Concavity
        Marker. The four stages run with their defaults but for the parameters here. Output
        port Mesh is the Submap TFI Mesher's output (quads with VirtualFaceId, VirtualFaceColor, FaceId,
        Smoothed, OnBoundary, VertexKind and the quality summary in the field data); output
        port Partition is the Virtual Face Partitioner's (one polygon per virtual face), to
        see why the mesh looks as it does. Both equal the four stages chained by hand. An
        error in a stage is reported once, naming the stage, and leaves both outputs empty.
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
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Partition" index="1"/>
      <DoubleVectorProperty name="ElementSize" command="SetElementSize"
                            number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>
          Target element size of the mesh, in model units. Boundary features much smaller
          than it are ignored. Must be positive.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AngleTolerance" command="SetAngleTolerance"
                            number_of_elements="1" default_values="60.0">
        <DoubleRangeDomain name="range" min="0.0" max="89.0"/>
        <Documentation>
          Concavity Marker: a node is reflex when its interior angle exceeds 270 - this many
          degrees (the paper uses 60).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="DiagramType" command="SetDiagramType"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Notch"/>
          <Entry value="1" text="Dent"/>
          <Entry value="2" text="Minimum Rectangles"/>
        </EnumerationDomain>
        <Documentation>
          Notch Diagram Builder: the notch diagram (the method), the dent diagram, or the
          fewest rectangles of a rectilinear face (other faces are refused with an error).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AngleWeight" command="SetAngleWeight"
                            number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0.0" max="10.0"/>
        <Documentation>
          Notch Diagram Builder: W_a of eqn 5, the weight of each |cos| of the angles a split
          line makes with the boundary edges at its ends.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LengthWeight" command="SetLengthWeight"
                            number_of_elements="1" default_values="2.0">
        <DoubleRangeDomain name="range" min="0.0" max="100.0"/>
        <Documentation>
          Notch Diagram Builder: W_l of eqn 5, the weight of a split line's length relative to
          the diagonal of the face's bounding box.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothHoleSplits" command="SetSmoothHoleSplits"
                         number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="0" max="16"/>
        <Documentation>
          Notch Diagram Builder: virtual reflex vertices put on each smooth (corner-free)
          hole, and on each hole with no reflex corner, so that split lines cut it (the
          paper splits circular holes in four).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingThreshold" command="SetSmoothingThreshold"
                            number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Submap TFI Mesher: a patch whose smallest scaled Jacobian after transfinite
          interpolation is below this has its interior nodes smoothed.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingIterations" command="SetSmoothingIterations"
                         number_of_elements="1" default_values="100" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Submap TFI Mesher: the most sweeps of the smoother over one patch.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>
          Threads for the faces of the input in stages 1 to 4 (or for a single face's search
          from its reflex vertices in stage 2 and its walk in stage 3); 0 (the default) uses
          one per core. The output does not depend on it.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeQuality" command="SetComputeQuality"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Submap TFI Mesher: compute the quality summary of the field data
          (MinScaledJacobian, OrthogonalQuadPercent).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputBoundaryEdges" command="SetOutputBoundaryEdges"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Submap TFI Mesher: also output the mesh's boundary edges as line cells, each with
          the input's own cell arrays of the input edge it lies on.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Art Gallery Submap"/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
        <!-- The partition lies under the mesh: shown on demand, not on Apply. -->
        <View type="None" port="1"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <!-- RidgeValley: ridge and valley lines via implicit surface fitting (Ohtake, Belyaev, Seidel 2004).
       Property names are the C++ setters without "Set"; every property documents its default. -->
  <ProxyGroup name="filters">

    <SourceProxy name="CSRBFImplicitFitter" class="vtkCSRBFImplicitFitter"
                 label="CSRBF Implicit Fitter">
      <Documentation
        short_help="Fit a multi-level compactly supported RBF implicit surface to a mesh."
        long_help="Stage 1 of ridge-valley detection: fits F(x) = 0 to the mesh vertices and normals with a multi-level CS-RBF (octree hierarchy, Wendland C4 kernel, local linear approximations, regularisation).">
        Fits the multi-level compactly supported RBF implicit surface of Ohtake, Belyaev and
        Seidel (SIGGRAPH 2004, Section 2) to a triangle mesh or to oriented points (a 3-component
        'Normals' point array). The output holds the centres of all levels with the arrays that
        define F (Normals, Coefficient, SupportRadius, Level) and field data reporting each level's
        solve (centres, non-zeros, iterations, residual, time). Connect it as the second input of
        Implicit Curvature. Normals must be consistently oriented outwards.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>A triangle mesh (polygons or triangle strips), or points with a 'Normals' array.</Documentation>
      </InputProperty>
      <IntVectorProperty name="UseInputNormals" command="SetUseInputNormals"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Use the input's point normals when present (default on); otherwise vertex normals are the area-weighted sums of the incident triangle normals.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumLevel" command="SetMaximumLevel"
                         number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="1" max="20"/>
        <Documentation>Cap on the number of octree levels (default 20). The finest level is chosen automatically to match the point spacing; a lower cap makes the finest level a clustering, i.e. a smoother fit.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SupportFactor" command="SetSupportFactor"
                            number_of_elements="1" default_values="4.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.75" max="8.0"/>
        <Documentation>Support radius of each level in octree-cell diagonals (default 4). Smaller is faster but bumpier; cost grows with its square.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FinestSupportFactor" command="SetFinestSupportFactor"
                            number_of_elements="1" default_values="6.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="2.0" max="32.0"/>
        <Documentation>Support radius of the finest level (the input points) in units of the measured point spacing (default 6).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RepresentativeFitRadius" command="SetRepresentativeFitRadius"
                            number_of_elements="1" default_values="0.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="8.0"/>
        <Documentation>Clustered centres on a least-squares quadric of the points within this many cell edges of each cell's centroid; 0 (default): the input point nearest the centroid.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumBlendCellSize" command="SetMinimumBlendCellSize"
                            number_of_elements="1" default_values="4.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="64.0"/>
        <Documentation>Levels whose octree cells are narrower than this many point spacings are value corrections without local tangent planes (default 4; 0: every level blends them, the paper's form). The blended tangent planes of the finest levels leave spacing-dependent ripples in the third derivatives.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Regularization" command="SetRegularization"
                            number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="100.0"/>
        <Documentation>Regularisation rho of the systems (Phi + rho I), relative to the kernel peak (default 0.1, the paper's). Larger values smooth more.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SolverTolerance" command="SetSolverTolerance"
                            number_of_elements="1" default_values="1e-4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-14" max="0.1"/>
        <Documentation>Relative residual at which each level's conjugate-gradient solve stops (default 1e-4).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations"
                         number_of_elements="1" default_values="2000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Iteration cap of each level's solve (default 2000); a warning names levels that stop before SolverTolerance.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Ridge-Valley"/>
      </Hints>
    </SourceProxy>


    <SourceProxy name="ImplicitCurvature" class="vtkImplicitCurvature" label="Implicit Curvature">
      <Documentation
        short_help="Curvatures and curvature derivatives of the fitted surface at the mesh vertices."
        long_help="Stage 2: projects every vertex onto F = 0 (Newton) and evaluates there, analytically, the normal, principal curvatures and directions and the curvature derivatives e_max, e_min.">
        Projects every mesh vertex onto the implicit surface F = 0 of the fit (second input) by Newton
        steps and evaluates there the outward normal, the principal curvatures k_max &gt;= k_min
        (positive where convex), the principal directions, and e = dk/dt along them, from the
        analytic derivatives of F. Output point arrays: Normals, MaxCurvature, MinCurvature,
        MaxDirection, MinDirection, MaxCurvatureDerivative, MinCurvatureDerivative,
        ProjectionDistance, IsValid (and MaxCurvatureSecondDerivative, MinCurvatureSecondDerivative
        when requested). Invalid vertices hold NaN and IsValid = 0.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>The triangle mesh (port 0).</Documentation>
      </InputProperty>
      <InputProperty name="Fit" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The output of CS-RBF Implicit Fit for this mesh (port 1).</Documentation>
      </InputProperty>
      <IntVectorProperty name="EvaluationLevel" command="SetEvaluationLevel"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="20"/>
        <Documentation>Evaluate the coarser fit F_k (levels 1..k only) for smoother results; 0 (default) uses all levels.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Precision" command="SetPrecision"
                            number_of_elements="1" default_values="1e-4">
        <DoubleRangeDomain name="range" min="1e-12" max="1"/>
        <Documentation>Projection stops when |F|/|grad F| &lt; Precision/d in the normalised frame (default 1e-4, the paper's).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations"
                         number_of_elements="1" default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Newton iteration cap per vertex (default 20).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumProjectionDistance" command="SetMaximumProjectionDistance"
                            number_of_elements="1" default_values="0.05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-6" max="10"/>
        <Documentation>Vertices moving farther than this fraction of the bounding diagonal are invalid (default 0.05).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ProjectPoints" command="SetProjectPoints"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Move the output points onto the surface (default off).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeSecondDerivatives" command="SetComputeSecondDerivatives"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Also output the exact de/dt arrays read by the Either and Analytic derivative tests (default on).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SecondDerivativesAtCrossingsOnly" command="SetSecondDerivativesAtCrossingsOnly"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>With ComputeSecondDerivatives: de/dt only at the vertices of edges where the Analytic test reads it (NaN elsewhere; much faster).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DifferencedFourthDerivatives" command="SetDifferencedFourthDerivatives"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>With ComputeSecondDerivatives on a CS-RBF fit: the 4th derivatives that de/dt needs from central differences of exact 3rd derivatives (default on; faster, same lines in the tests) instead of the exact 4th-order evaluation.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SampleCoarseLevels" command="SetSampleCoarseLevels"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Evaluate the coarse levels of a CS-RBF fit once per cell of a fine grid and expand them to the vertices (faster, but the expansions step across the cell faces and make e noisier; default off).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FiniteDifferenceStep" command="SetFiniteDifferenceStep"
                            number_of_elements="1" default_values="1e-3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-8" max="0.1"/>
        <Documentation>Step of the finite-difference fallback for implicit functions without analytic higher derivatives, as a fraction of the diagonal (default 1e-3).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Ridge-Valley"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="RidgeValleyExtractor" class="vtkRidgeValleyExtractor" label="Ridge Valley Extractor">
      <Documentation
        short_help="Trace ridge and valley lines as zero crossings of the curvature derivatives."
        long_help="Stage 3: zero crossings of e_max (ridges) and e_min (valleys) on mesh edges with the paper's tests, joined across triangles into polylines.">
        Finds the zero crossings of e_max on mesh edges where k_max &gt; |k_min| and k_max is a
        maximum (ridges), and mirrored for valleys, joins them across triangles (triple junctions at
        triangle centroids) and chains them into polylines. Output: cell array FeatureType
        (1 ridge, 2 valley), point arrays Curvature, MeshEdge, EdgeParameter.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array1" attribute_type="point" number_of_components="1"/>
        <InputArrayDomain name="input_array3" attribute_type="point" number_of_components="3"/>
        <Documentation>The output of Implicit Curvature.</Documentation>
      </InputProperty>
      <StringVectorProperty name="MaxCurvatureArray" label="Max Curvature Array" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="0;0;0;0;MaxCurvature" default_values_delimiter=";"
                            panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array1">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <!-- keep the default array name instead of the first array of the input -->
          <NoDefault/>
        </Hints>
        <Documentation>Point array holding k_max (default MaxCurvature).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MinCurvatureArray" label="Min Curvature Array" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="1;0;0;0;MinCurvature" default_values_delimiter=";"
                            panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array1">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <!-- keep the default array name instead of the first array of the input -->
          <NoDefault/>
        </Hints>
        <Documentation>Point array holding k_min (default MinCurvature).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MaxDirectionArray" label="Max Direction Array" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="2;0;0;0;MaxDirection" default_values_delimiter=";"
                            panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array3">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <!-- keep the default array name instead of the first array of the input -->
          <NoDefault/>
        </Hints>
        <Documentation>Point array holding t_max (default MaxDirection).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MinDirectionArray" label="Min Direction Array" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="3;0;0;0;MinDirection" default_values_delimiter=";"
                            panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array3">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <!-- keep the default array name instead of the first array of the input -->
          <NoDefault/>
        </Hints>
        <Documentation>Point array holding t_min (default MinDirection).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MaxDerivativeArray" label="Max Derivative Array" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="4;0;0;0;MaxCurvatureDerivative" default_values_delimiter=";"
                            panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array1">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <!-- keep the default array name instead of the first array of the input -->
          <NoDefault/>
        </Hints>
        <Documentation>Point array holding e_max (default MaxCurvatureDerivative).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MinDerivativeArray" label="Min Derivative Array" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="5;0;0;0;MinCurvatureDerivative" default_values_delimiter=";"
                            panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array1">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <!-- keep the default array name instead of the first array of the input -->
          <NoDefault/>
        </Hints>
        <Documentation>Point array holding e_min (default MinCurvatureDerivative).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ValidityArray" label="Validity Array" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="6;0;0;0;IsValid" default_values_delimiter=";"
                            panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array1">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <!-- keep the default array name instead of the first array of the input -->
          <NoDefault/>
        </Hints>
        <Documentation>Point array marking usable vertices (default IsValid).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="DerivativeTest" command="SetDerivativeTest"
                         number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="FiniteDifference"/>
          <Entry value="1" text="Analytic"/>
          <Entry value="2" text="Either"/>
        </EnumerationDomain>
        <Documentation>How maxima (ridges) are told from minima: FiniteDifference, the paper's test (4) on the edge's end values; Analytic, the sign of the exact de/dt (needs the curvature stage's second derivatives); Either (default), a crossing that passes one of the two, in a line that passes the analytic test at one crossing at least.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ExtractRidges" command="SetExtractRidges"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Trace ridges (default on).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ExtractValleys" command="SetExtractValleys"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Trace valleys (default on).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="UmbilicTolerance" command="SetUmbilicTolerance"
                            number_of_elements="1" default_values="0.01" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Vertices with k_max - k_min below this fraction of |k_max| + |k_min| are near umbilics and take no part in crossings (default 0.01).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BoundaryRings" command="SetBoundaryRings"
                         number_of_elements="1" default_values="10" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Edge rings next to mesh boundaries where no lines are traced (default 10).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BridgeGaps" command="SetBridgeGaps"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Join two line ends across a single mesh edge whose zero crossing of e fails only the extremum test (default on).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="JoinGaps" command="SetJoinGaps"
                            number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Join line ends that face each other (within 45 degrees) across gaps of up to this many mean edge lengths (default 0: off; the noise adaptation of Ridge Valley Lines uses 3).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <!-- the mesh stays visible under the lines -->
        <Visibility replace_input="0"/>
        <Representation view="RenderView" type="RidgeValleyLinesRepresentation"/>
        <ShowInMenu category="Ridge-Valley"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="RidgeStrengthFilter" class="vtkRidgeStrengthFilter" label="Ridge Strength Filter">
      <Documentation
        short_help="Per-line strength, threshold and rendering thickness of ridge/valley lines."
        long_help="Stage 4: strength T = integral of |k| ds of every connected line (trapezoid rule), thresholding, and a Thickness array.">
        Computes the strength T of every connected line (polylines meeting at junctions form one
        line) by the trapezoid rule, drops lines below Threshold, and adds the cell arrays Strength
        and LineId and the point array Thickness.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The output of Ridge Valley Extractor.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Threshold" command="SetThreshold"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Drop lines whose strength T (integral of |k| ds, scale independent) is below this (default 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ThicknessScale" command="SetThicknessScale"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Mean rendering thickness in mean segment lengths; thickness is proportional to |k| (default 0.5).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <!-- the mesh stays visible under the lines -->
        <Visibility replace_input="0"/>
        <Representation view="RenderView" type="RidgeValleyLinesRepresentation"/>
        <ShowInMenu category="Ridge-Valley"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="RidgeValleyLines" class="vtkRidgeValleyLines" label="Ridge Valley Lines">
      <Documentation
        short_help="Ridge and valley lines of a triangle mesh in one step."
        long_help="Fits a multi-level CS-RBF implicit surface, evaluates curvatures and their derivatives, traces ridges and valleys and thresholds them by strength (Ohtake, Belyaev and Seidel, SIGGRAPH 2004).">
        The whole RidgeValley pipeline in one filter. Changing Threshold or ThicknessScale re-runs
        only the strength stage; only the fit properties or a new input refit. Output: polylines
        with FeatureType (1 ridge, 2 valley), Strength, LineId, Curvature, Thickness.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>A triangle mesh with consistently outward-oriented faces.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Threshold" command="SetThreshold"
                            number_of_elements="1" default_values="-1">
        <DoubleRangeDomain name="range" min="-1"/>
        <Documentation>Drop lines whose strength T (integral of |k| ds, scale independent) is below this. -1 (default): automatic, 0 on a mesh taken as exact and 1 on a noise-adapted one, whose weak lines are mostly noise; 0 keeps every line (the paper's figures use 0.5 to 2).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingLevels" command="SetSmoothingLevels"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="19"/>
        <Documentation>Evaluate curvature on the fit without its N finest levels, for smoother, less fragmented lines (default 0).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NoiseAdaptation" command="SetNoiseAdaptation"
                         number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Off"/>
          <Entry value="1" text="Auto"/>
          <Entry value="2" text="On"/>
        </EnumerationDomain>
        <Documentation>Estimate the vertex noise after the fit; when it exceeds 4 % of the mesh spacing or hardly shrinks on a finer level, as on marching cubes without projection or a scanner's texture (Auto), or always (On), refit smoother (regularisation 2, support factor 8) and trace on a coarser level chosen from the estimate (SmoothingLevels overrides the level); Auto is the default, a clean mesh keeps the lines of Off. Off takes the mesh as exact.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ExtractRidges" command="SetExtractRidges"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Trace ridges (default on).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ExtractValleys" command="SetExtractValleys"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Trace valleys (default on).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Precision" command="SetPrecision"
                            number_of_elements="1" default_values="1e-4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-12" max="1"/>
        <Documentation>Projection precision epsilon (default 1e-4).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumLevel" command="SetMaximumLevel"
                         number_of_elements="1" default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="20"/>
        <Documentation>Cap on the number of fitted levels (default 20).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SupportFactor" command="SetSupportFactor"
                            number_of_elements="1" default_values="4.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.75" max="8.0"/>
        <Documentation>Support radius of the clustered levels in octree-cell diagonals (default 4).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Regularization" command="SetRegularization"
                            number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="100.0"/>
        <Documentation>Regularisation rho of the fit (default 0.1).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="DerivativeTest" command="SetDerivativeTest"
                         number_of_elements="1" default_values="2" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="FiniteDifference"/>
          <Entry value="1" text="Analytic"/>
          <Entry value="2" text="Either"/>
        </EnumerationDomain>
        <Documentation>How maxima are told from minima: the paper's test (4), the sign of the exact de/dt, or either of the two (default).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="UmbilicTolerance" command="SetUmbilicTolerance"
                            number_of_elements="1" default_values="0.01" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Relative curvature gap below which vertices count as umbilic (default 0.01).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BoundaryRings" command="SetBoundaryRings"
                         number_of_elements="1" default_values="10" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Edge rings next to mesh boundaries without lines (default 10).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BridgeGaps" command="SetBridgeGaps"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Join two line ends across a single mesh edge whose zero crossing of e fails only the extremum test (default on).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ThicknessScale" command="SetThicknessScale"
                            number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Mean rendering thickness in mean segment lengths (default 0.5).</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Lines">
        <Property name="Threshold"/>
        <Property name="ExtractRidges"/>
        <Property name="ExtractValleys"/>
        <Property name="ThicknessScale"/>
      </PropertyGroup>
      <PropertyGroup label="Surface fit">
        <Property name="SmoothingLevels"/>
        <Property name="NoiseAdaptation"/>
        <Property name="MaximumLevel"/>
        <Property name="SupportFactor"/>
        <Property name="Regularization"/>
        <Property name="Precision"/>
      </PropertyGroup>
      <PropertyGroup label="Tracing">
        <Property name="DerivativeTest"/>
        <Property name="UmbilicTolerance"/>
        <Property name="BoundaryRings"/>
        <Property name="BridgeGaps"/>
      </PropertyGroup>
      <Hints>
        <!-- the mesh stays visible under the lines -->
        <Visibility replace_input="0"/>
        <Representation view="RenderView" type="RidgeValleyLinesRepresentation"/>
        <ShowInMenu category="Ridge-Valley"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="representations">
    <!-- The lines' display in a render view: ParaView's GeometryRepresentation under its own name,
         so that the plugin's display defaults (vtkRidgeValleyPluginSettings.cxx: lines 3 pixels
         wide) apply to the lines and to nothing else. -->
    <PVRepresentationProxy name="RidgeValleyLinesRepresentation"
                           class="vtkPVCompositeRepresentation"
                           processes="client|renderserver|dataserver"
                           base_proxygroup="representations"
                           base_proxyname="GeometryRepresentation">
      <Documentation>
        The display of ridge and valley lines: ParaView's surface/geometry representation with
        lines 3 pixels wide; coloured by FeatureType with a two-colour legend, "ridge" and "valley".
      </Documentation>
    </PVRepresentationProxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="TriangleMeshReader" class="vtkTriangleMeshReader" label="RidgeValley Mesh Reader">
      <Documentation
        short_help="Read a triangle mesh: PLY (faces or triangle strips) or OFF."
        long_help="vtkTriangleMeshReader: PLY 1.0 in every encoding, including the tristrips element of Stanford and Cyberware scans (e.g. igea.ply), which the stock PLY reader reads without triangles; ascii OFF. Every count is checked against the file before anything is allocated.">
        Reads .ply (faces and triangle strips, ascii and binary) and ascii .off files as triangle meshes,
        with their normals if the file has them. A malformed file gives one error naming the reason
        and an empty output.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The mesh file (.ply or .off).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="ply off" file_description="RidgeValley mesh (PLY with triangle strips, OFF)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

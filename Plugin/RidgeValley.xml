<ServerManagerConfiguration>
  <!-- RidgeValley: ridge and valley lines via implicit surface fitting (Ohtake, Belyaev, Seidel 2004).
       Property names are the C++ setters without "Set"; every property documents its default. -->
  <ProxyGroup name="filters">

    <SourceProxy name="CSRBFImplicitFitter" class="vtkCSRBFImplicitFitter"
                 label="CS-RBF Implicit Fit">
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
        </DataTypeDomain>
        <Documentation>A triangle mesh (polygons or triangle strips), or points with a 'Normals' array.</Documentation>
      </InputProperty>
      <IntVectorProperty name="UseInputNormals" command="SetUseInputNormals"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Use the input's point normals when present (default on); otherwise vertex normals are the area-weighted sums of the incident triangle normals.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumLevel" command="SetMaximumLevel"
                         number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="1" max="20"/>
        <Documentation>Cap on the number of octree levels (default 16). The finest level is chosen automatically to match the point spacing; a lower cap makes the finest level a clustering, i.e. a smoother fit.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SupportFactor" command="SetSupportFactor"
                            number_of_elements="1" default_values="4.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.75" max="8.0"/>
        <Documentation>Support radius of each level in octree-cell diagonals (default 4). Smaller is faster but bumpier; cost grows with its square.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FinestSupportFactor" command="SetFinestSupportFactor"
                            number_of_elements="1" default_values="8.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="2.0" max="32.0"/>
        <Documentation>Support radius of the finest level (the input points) in units of the measured point spacing (default 8).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Regularization" command="SetRegularization"
                            number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="100.0"/>
        <Documentation>Regularisation rho of the systems (Phi + rho I), relative to the kernel peak (default 0.1, the paper's). Larger values smooth more.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SolverTolerance" command="SetSolverTolerance"
                            number_of_elements="1" default_values="1e-7" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-14" max="0.1"/>
        <Documentation>Relative residual at which each level's conjugate-gradient solve stops (default 1e-7).</Documentation>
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

  </ProxyGroup>
</ServerManagerConfiguration>

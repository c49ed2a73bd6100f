<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- paraview.simple names the constructor after the label: Autodesk3DSReader(FileName=...) -->
    <SourceProxy name="lib3dscReader" class="vtk3DSReader" label="Autodesk 3DS Reader">
      <Documentation short_help="Reads Autodesk 3D Studio .3ds, .prj and .mli files.">
        One partitioned dataset per 3DS mesh object, named after it, with texture coordinates,
        smoothing-group normals, per-face material indices and the material table in field data.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The .3ds, .prj or .mli file to read.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ComputeNormals" command="SetComputeNormals" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Normals from the smoothing groups (vertices are copied where groups split them).
          Off keeps the file's vertices only, without normals.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Strict" command="SetStrict" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Treat every problem the lenient default survives (and reports as a warning) as an error.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="3ds prj mli" file_description="3D Studio files" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

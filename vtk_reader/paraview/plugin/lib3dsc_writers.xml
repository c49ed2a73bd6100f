<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <!-- File > Save Data offers it for .3ds; paraview.simple: SaveData("x.3ds", proxy) -->
    <WriterProxy name="lib3dscWriter" class="vtk3DSWriter" label="Autodesk 3DS Writer">
      <Documentation short_help="Writes Autodesk 3D Studio .3ds files.">
        One 3DS mesh object per polydata partition (or block), named after its assembly node,
        block name or ObjectName field; polygons and strips as triangles, texture coordinates,
        the reader's materials (else one per cell colour, else one default material). Meshes
        over 65535 vertices or faces are split into objects name.1, name.2, ...
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
          <DataType value="vtkPartitionedDataSet" />
          <DataType value="vtkPartitionedDataSetCollection" />
          <DataType value="vtkMultiBlockDataSet" />
        </DataTypeDomain>
        <Documentation>The data to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .3ds file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="LongNames" command="SetLongNames" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Keep names up to 63 bytes instead of 3D Studio's 10 (objects) and 16 (materials).
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ColorArrayName" command="SetColorArrayName"
                            number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>
          The unsigned char cell colour array that gives the materials of a block without the
          reader's material table; empty: the active cell scalars.
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0" />
        <Property name="FileName" show="0" />
        <WriterFactory extensions="3ds" file_description="3D Studio Files" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

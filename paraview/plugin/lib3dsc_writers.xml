<ServerManagerConfiguration>
  <ProxyGroup name="internal_writers">
    <!-- vtk3DSWriter itself; lib3dscWriter runs it on the rank that writes -->
    <WriterProxy name="lib3dscWriterCore" class="vtk3DSWriter" label="Autodesk 3DS Writer">
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .3ds file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="LongNames" command="SetLongNames" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Keep names up to 63 bytes instead of 3D Studio's 10 (objects) and 16 (materials):
          leaves the 3DS limit (lib3ds 1.3 keeps 63 bytes; 3D Studio cuts them).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DosTextureNames" command="SetDosTextureNames" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Write texture map file names in DOS 8.3 form (upper case, stem and extension cut to 8
          and 3 characters, folders dropped), the only names 3D Studio (DOS) opens.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ColorArrayName" command="SetColorArrayName"
                            number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>
          The unsigned char cell colour array that gives the materials of a block without the
          reader's material table; empty: the active cell scalars.
        </Documentation>
      </StringVectorProperty>
    </WriterProxy>
  </ProxyGroup>
  <ProxyGroup name="writers">
    <!-- File > Save Data offers it for .3ds in serial and parallel sessions;
         paraview.simple: SaveData("x.3ds", proxy).  vtk3DSParallelWriter gathers every
         rank's blocks to rank 0, which writes the one file. -->
    <PSWriterProxy name="lib3dscWriter" class="vtk3DSParallelWriter" file_name_method="SetFileName"
                   base_proxygroup="internal_writers" base_proxyname="ParallelSerialWriter"
                   label="Autodesk 3DS Writer">
      <Documentation short_help="Writes Autodesk 3D Studio .3ds files.">
        One 3DS mesh object per polydata partition (or block), named after its assembly node,
        block name or ObjectName field; polygons and strips as triangles, texture coordinates,
        the reader's materials (else one per cell colour, else one default material). Meshes
        over 65535 vertices or faces are split into objects name.1, name.2, ... In a parallel
        session every rank's blocks are gathered to rank 0, which writes one file.
      </Documentation>
      <SubProxy>
        <Proxy name="Writer" proxygroup="internal_writers" proxyname="lib3dscWriterCore" />
        <ExposedProperties>
          <Property name="LongNames" />
          <Property name="DosTextureNames" />
          <Property name="ColorArrayName" />
        </ExposedProperties>
      </SubProxy>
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
      <Hints>
        <Property name="Input" show="0" />
        <Property name="FileName" show="0" />
        <WriterFactory extensions="3ds" file_description="3D Studio Files" />
      </Hints>
    </PSWriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

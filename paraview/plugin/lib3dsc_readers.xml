<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- paraview.simple names the constructor after the label: Autodesk3DSReader(FileName=...) -->
    <SourceProxy name="lib3dscReader" class="vtk3DSReader" label="Autodesk 3DS Reader">
      <Documentation short_help="Reads Autodesk 3D Studio .3ds, .prj and .mli files.">
        One partitioned dataset per mesh drawn by the keyframer (instances included, placed and
        animated over the keyframer's frames), or per mesh object as stored; with texture
        coordinates, smoothing-group normals, per-face material indices and the material table in
        field data.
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
      <IntVectorProperty name="Placement" command="SetPlacement" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Keyframer" />
          <Entry value="1" text="AsStored" />
        </EnumerationDomain>
        <Documentation>
          Keyframer: every node that draws a mesh gives a partition (instances included), placed
          by the keyframer at the current time; a hidden node's partition is empty.
          AsStored: one partition per mesh, vertices as the file stores them, no time steps.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaterialColors" command="SetMaterialColors" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Cell array MaterialColor: each face's diffuse colour (RGB, unsigned char; 150, 150, 150
          for faces without a defined material). Colour by it with Map Scalars off to see the
          materials.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaterialTableInPartitions" command="SetMaterialTableInPartitions"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          The material table in every partition's field data too, not only in the collection's.
          Off (the default here) keeps the Information panel and every representation from
          counting its arrays once per partition; turn it on before a filter that keeps only
          partition field data (Merge Blocks) when the table is to travel with the meshes.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ResolveTextures" command="SetResolveTextures" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Field data TextureFile (the full path of the block's texture file, found by name in any
          case next to the model, then in TextureSearchPath) and TextureMaterial (its material).
          lib3dsc_paraview.show_scene uses them to show textured blocks textured.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TextureSearchPath" command="AddTextureSearchPath"
                            clean_command="ClearTextureSearchPaths" repeat_command="1"
                            number_of_elements_per_command="1" number_of_elements="0"
                            animateable="0" panel_visibility="advanced">
        <Documentation>
          Folders searched for texture files after the model's own, in order.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MaterialTextureFiles" command="GetMaterialTextureFiles"
                            information_only="1">
        <StringArrayHelper />
        <Documentation>
          After an update with ResolveTextures on: the texture file found for each material of the
          table, or empty. lib3dsc_paraview.show_scene textures each material's faces with it.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" repeatable="1" information_only="1">
        <TimeStepsInformationHelper />
        <Documentation>
          The keyframer segment's frames, when the file animates and Placement is Keyframer.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Strict" command="SetStrict" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Treat every problem the lenient default survives (and reports as a warning) as an error.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="3ds prj mli" file_description="3D Studio files" />
        <!-- lib3dsc_representations.xml: MaterialColor (the active cell scalars, which Show
             colours by) drawn as the colours themselves -->
        <RepresentationType view="RenderView" type="3DS Materials" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- Surface with its colour array drawn as colours (MaterialColor): what File > Open + Apply
         shows for the reader's output (its RepresentationType hint). -->
    <RepresentationProxy name="lib3dscMaterialsRepresentation" class="vtk3DSMaterialsRepresentation"
                         processes="client|dataserver|renderserver"
                         base_proxygroup="representations" base_proxyname="SurfaceRepresentation">
      <Documentation>
        A surface whose colour array (the 3DS reader's MaterialColor) gives the colours
        directly, whatever Map Scalars says.
      </Documentation>
    </RepresentationProxy>
    <Extension name="GeometryRepresentation">
      <RepresentationType subproxy="lib3dscMaterialsRepresentation" subtype="Surface"
                          text="3DS Materials" />
      <SubProxy>
        <Proxy name="lib3dscMaterialsRepresentation" proxygroup="representations"
               proxyname="lib3dscMaterialsRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>

// SPDX-License-Identifier: BSD-3-Clause
// Imports a file with an installed vtk3DSSceneImporter (nothing rendered) and
// prints what it made: one actor per drawn node of a file whose meshes have one
// material each, its cameras and lights.
#include "vtk3DSSceneImporter.h"

#include <vtkActorCollection.h>
#include <vtkLightCollection.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <cstdio>

int main(int argc, char **argv)
{
    if (argc != 2)
        return 2;
    vtkNew<vtk3DSSceneImporter> importer;
    importer->SetFileName(argv[1]);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    importer->SetRenderWindow(window);
    importer->Update();
    vtkRenderer *renderer = importer->GetRenderer();
    if (renderer == nullptr)
        return 1;
    std::printf("drawn_nodes %d cameras %lld lights %d\n", renderer->GetActors()->GetNumberOfItems(),
                static_cast<long long>(importer->GetNumberOfCameras()), renderer->GetLights()->GetNumberOfItems());
    return 0;
}

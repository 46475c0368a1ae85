#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""The seed paper's rendering stack, rebuilt from its published description for a timing
comparison (rendering-and-papercraft.md §4): each structure rendered alone off-screen with VTK's
depth peeling (occlusion ratio 0.1, at most 10 peels), white background, one shared camera, then
the renders multiplied. Written from the description, not from the seed code (which has no licence).

Usage: seed_vtk_depth_peeling.py DATA_DIR WIDTH HEIGHT OUT.png
Prints one line: vtk_depth_peeling_s=... load_s=... render_s=... composite_s=... with_import_s=...
(with_import_s also counts importing numpy and VTK, as a command of this stack would pay them;
only the interpreter's own start, a few tens of ms, is outside it).
"""
import time

process_started = time.perf_counter()

import glob
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy

data, width, height, out = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
atlas = os.path.join(data, "spl-abdominal-atlas", "Data")
# The pelvis scene of ../shared/data/README.md, the same files as configs/examples/pelvis.toml.
layers = [
    ((0.0, 1.0, 1.0), ["Model_299_Pelvis.vtk", "Model_600_Sacrum.vtk", "Model_50[1-5]_Lumbar*.vtk"]),
    ((1.0, 0.0, 1.0), ["*psoas*.vtk", "*iliacus*.vtk", "*gluteus*.vtk"]),
    ((1.0, 1.0, 0.0), ["Model_7_aorta.vtk", "Model_8_inferior_vena_cava.vtk", "*iliac_artery*.vtk", "*iliac_vein*.vtk"]),
]

started = time.perf_counter()
polydata = []
for colour, patterns in layers:
    files = sorted({f for p in patterns for f in glob.glob(os.path.join(atlas, p))})
    meshes = []
    for f in files:
        reader = vtk.vtkPolyDataReader()
        reader.SetFileName(f)
        reader.Update()
        meshes.append(reader.GetOutput())
    polydata.append((colour, meshes))
loaded = time.perf_counter()

bounds = vtk.vtkAppendPolyData()
for _, meshes in polydata:
    for m in meshes:
        bounds.AddInputData(m)
bounds.Update()

window = vtk.vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetSize(width, height)
window.SetAlphaBitPlanes(1)
window.SetMultiSamples(0)

product = None
for colour, meshes in polydata:
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1.0, 1.0, 1.0)
    renderer.SetUseDepthPeeling(1)
    renderer.SetMaximumNumberOfPeels(10)
    renderer.SetOcclusionRatio(0.1)
    for m in meshes:
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputData(m)
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(*colour)
        actor.GetProperty().SetOpacity(0.35)
        renderer.AddActor(actor)
    camera = renderer.GetActiveCamera()
    camera.SetParallelProjection(1)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(0, 1, 0)   # anterior view: camera in front of the patient
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCamera(bounds.GetOutput().GetBounds())
    window.AddRenderer(renderer)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    image = grab.GetOutput()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, 3).astype(np.float32) / 255.0
    product = pixels if product is None else product * pixels
    window.RemoveRenderer(renderer)
rendered = time.perf_counter()

# VTK images are stored bottom row first, as grabbed, so the rows go back unchanged.
result = (np.clip(product, 0, 1) * 255).astype(np.uint8)
writer_image = vtk.vtkImageData()
writer_image.SetDimensions(width, height, 1)
writer_image.GetPointData().SetScalars(numpy_to_vtk(result.reshape(-1, 3), deep=True))
writer = vtk.vtkPNGWriter()
writer.SetFileName(out)
writer.SetInputData(writer_image)
writer.Write()
done = time.perf_counter()

print(f"vtk_depth_peeling_s={done - started:.3f} load_s={loaded - started:.3f} "
      f"render_s={rendered - loaded:.3f} composite_s={done - rendered:.3f} "
      f"with_import_s={done - process_started:.3f}")

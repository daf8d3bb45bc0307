#!/usr/bin/python3
"""Renders meshes side by side into one PNG with VTK: flat shading, one camera for every
panel of a row (set from its first mesh), sharp edges (dihedral angle above
FEATURE_ANGLE) drawn in black, a label under each panel. The panels make one row, or
rows of --columns panels each (every row its own camera). A mesh given as NAME.ply with
face colours (fpsmooth smooth --feature-out) is drawn in its colours.

usage: xvfb-run -a /usr/bin/python3 bench/render.py OUT.png [--azimuth A] [--elevation E]
           [--zoom Z] [--columns N] [--grey] LABEL=MESH.ply [LABEL=MESH.ply ...]

Debian's VTK needs an X server, hence xvfb-run. Meshes must be PLY or OBJ (VTK has no
OFF reader): `fpsmooth smooth IN OUT.ply` and `fpsmooth noise` write PLY by extension.
"""
import argparse
import sys

import vtk

PANEL = 420
FEATURE_ANGLE = 40.0


def read(path):
    reader = vtk.vtkPLYReader() if path.lower().endswith(".ply") else vtk.vtkOBJReader()
    reader.SetFileName(path)
    reader.Update()
    mesh = reader.GetOutput()
    if mesh.GetNumberOfCells() == 0:
        sys.exit(f"render.py: {path}: no faces read")
    return mesh


def mesh_actor(mesh):
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(mesh)
    colours = mesh.GetCellData().GetScalars()
    if colours is not None and colours.GetNumberOfComponents() == 3:
        mapper.SetScalarModeToUseCellData()
        mapper.SetColorModeToDirectScalars()
    else:
        mapper.ScalarVisibilityOff()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetInterpolationToFlat()
    if colours is None:
        prop.SetColor(0.80, 0.82, 0.86)
    prop.SetAmbient(0.15)
    prop.SetDiffuse(0.85)
    return actor


def edge_actor(mesh):
    edges = vtk.vtkFeatureEdges()
    edges.SetInputData(mesh)
    edges.SetFeatureAngle(FEATURE_ANGLE)
    edges.FeatureEdgesOn()
    edges.BoundaryEdgesOn()
    edges.ManifoldEdgesOff()
    edges.NonManifoldEdgesOff()
    edges.ColoringOff()
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(edges.GetOutputPort())
    mapper.ScalarVisibilityOff()
    mapper.SetResolveCoincidentTopologyToPolygonOffset()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.05, 0.05, 0.05)
    actor.GetProperty().SetLineWidth(1.5)
    return actor


def label_actor(text):
    actor = vtk.vtkTextActor()
    actor.SetInput(text)
    actor.GetTextProperty().SetFontSize(17)
    actor.GetTextProperty().SetColor(0, 0, 0)
    actor.GetTextProperty().SetJustificationToCentered()
    actor.SetPosition(PANEL / 2, 8)
    return actor


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("out")
    p.add_argument("panels", nargs="+", help="LABEL=MESH")
    p.add_argument("--azimuth", type=float, default=30)
    p.add_argument("--elevation", type=float, default=25)
    p.add_argument("--zoom", type=float, default=1.3)
    p.add_argument("--columns", type=int, default=0, help="panels per row, each row its own camera (0: one row)")
    p.add_argument("--grey", action="store_true", help="write a grey-level PNG (a third of the size)")
    a = p.parse_args()
    panels = [x.split("=", 1) for x in a.panels]
    columns = a.columns if a.columns > 0 else len(panels)
    rows = (len(panels) + columns - 1) // columns
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(PANEL * columns, PANEL * rows)
    camera = None
    for k, (label, path) in enumerate(panels):
        mesh = read(path)
        row, column = divmod(k, columns)
        if column == 0:
            camera = None
        renderer = vtk.vtkRenderer()
        top = 1 - row / rows
        renderer.SetViewport(column / columns, top - 1 / rows, (column + 1) / columns, top)
        renderer.SetBackground(1, 1, 1)
        renderer.AddActor(mesh_actor(mesh))
        renderer.AddActor(edge_actor(mesh))
        renderer.AddActor2D(label_actor(label))
        if camera is None:
            renderer.ResetCamera()
            camera = renderer.GetActiveCamera()
            camera.Azimuth(a.azimuth)
            camera.Elevation(a.elevation)
            camera.OrthogonalizeViewUp()
            camera.Zoom(a.zoom)
            renderer.ResetCameraClippingRange()
        else:
            renderer.SetActiveCamera(camera)
        light = vtk.vtkLight()
        light.SetLightTypeToHeadlight()
        renderer.AddLight(light)
        window.AddRenderer(renderer)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    image = grab
    if a.grey:
        image = vtk.vtkImageLuminance()
        image.SetInputConnection(grab.GetOutputPort())
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(a.out)
    writer.SetInputConnection(image.GetOutputPort())
    writer.Write()
    print(f"wrote {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()

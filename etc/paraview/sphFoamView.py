"""ParaView macro / script for an sphFoam case: the particles coloured by velocity magnitude
(boundary particles grey), the free surface of surfaceExtract on top, and the time.

    cd <case> && paraview --script=$SPHFOAM_DIR/etc/paraview/sphFoamView.py
    or: Macros > Import new macro... (then the case is $SPHFOAM_CASE or the current directory)
"""
import os

from paraview.simple import (AnnotateTime, Calculator, ColorBy, GetActiveViewOrCreate,
                             GetAnimationScene, GetColorTransferFunction, PVDReader, Render, Show,
                             Threshold)

case = os.environ.get("SPHFOAM_CASE", os.getcwd())
particles_file = os.path.join(case, "particles.pvd")
if not os.path.exists(particles_file):
    raise RuntimeError(particles_file + " not found: run sphFoam in the case, or set SPHFOAM_CASE")

view = GetActiveViewOrCreate("RenderView")
particles = PVDReader(registrationName="particles", FileName=particles_file)
speed = Calculator(registrationName="|U|", Input=particles)
speed.ResultArrayName = "|U|"
speed.Function = "mag(velocity)"

def show_kinds(source, name, lowest, highest):
    """The particles of kinds lowest..highest (0 fluid, 1 fixed, 2 moving) drawn as points."""
    selection = Threshold(registrationName=name, Input=source)
    selection.Scalars = ["POINTS", "kind"]
    selection.LowerThreshold = lowest
    selection.UpperThreshold = highest
    display = Show(selection, view)
    display.Representation = "Points"
    display.PointSize = 3
    display.RenderPointsAsSpheres = 1
    return display


# Fluid coloured by |U|; boundaries grey.
fluid_display = show_kinds(speed, "fluid", 0, 0)
ColorBy(fluid_display, ("POINTS", "|U|"))
speed_colours = GetColorTransferFunction("|U|")
speed_colours.ApplyPreset("Jet", True)
speed_colours.AutomaticRescaleRangeMode = "Grow and update every timestep"  # t = 0 is at rest
fluid_display.SetScalarBarVisibility(view, True)
walls_display = show_kinds(particles, "boundaries", 1, 2)
walls_display.ColorArrayName = ["POINTS", ""]
walls_display.AmbientColor = walls_display.DiffuseColor = [0.45, 0.45, 0.45]

surface_file = os.path.join(case, "postProcessing", "surfaceExtract", "surface.pvd")
if os.path.exists(surface_file):
    surface = PVDReader(registrationName="free surface", FileName=surface_file)
    surface_display = Show(surface, view)
    surface_display.ColorArrayName = ["POINTS", ""]
    surface_display.AmbientColor = surface_display.DiffuseColor = [0.0, 0.0, 0.0]
    surface_display.LineWidth = 3

time_label = AnnotateTime(registrationName="time")
time_label.Format = "t = {time:.3f} s"
Show(time_label, view)

# 2D cases live in the x-z plane: look along +y with z up.
bounds = particles.GetDataInformation().GetBounds()
if bounds[3] - bounds[2] < 1e-12:
    view.CameraPosition = [0.5 * (bounds[0] + bounds[1]), -10.0, 0.5 * (bounds[4] + bounds[5])]
    view.CameraFocalPoint = [0.5 * (bounds[0] + bounds[1]), 0.0, 0.5 * (bounds[4] + bounds[5])]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraParallelProjection = 1
view.ResetCamera()
if bounds[3] - bounds[2] < 1e-12:
    view.CameraParallelScale = 0.3 * (bounds[1] - bounds[0])  # the water, not the empty domain
GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
Render()

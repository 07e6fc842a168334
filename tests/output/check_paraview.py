"""Opens the XDMF indexes of a sample run with ParaView 5.11's stock XDMF2 reader, as a user
would, and checks the time steps, the arrays, the numbers of cells and points, and the values
against h5py. Renders the particles coloured by species and the porosity into the working
directory. CTest fails the test on any error that VTK, XDMF or HDF5 print.

Usage: xvfb-run -a pvbatch check_paraview.py SAMPLE_PROGRAM
       (SAMPLE_PROGRAM built from tests/unit/output/make_sample_output.cpp)
       xvfb-run -a pvbatch check_paraview.py --run-dir DIR   (the directory of a `riser run`)
"""
import pathlib
import subprocess
import sys
import tempfile

import h5py
import numpy
from paraview import servermanager, simple
from vtkmodules.numpy_interface import dataset_adapter
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def snapshot_files(run_dir):
    return sorted((run_dir / "snapshots").glob("*.h5"))


def fetch_merged(reader, time):
    """The reader's output at `time` as one data set (particle steps are multiblocks)."""
    merged = simple.MergeBlocks(Input=reader)
    merged.UpdatePipeline(time)
    return dataset_adapter.WrapDataObject(servermanager.Fetch(merged))


def open_index(path, times):
    reader = simple.XDMFReader(FileNames=[str(path)])
    reader.UpdatePipelineInformation()
    steps = list(reader.TimestepValues)
    check(steps == times, f"{path.name}: time steps {steps}, expected {times}")
    return reader


def check_gas(run_dir, times):
    reader = open_index(run_dir / "gas.xdmf", times)
    arrays = set(reader.CellArrayStatus)
    check(arrays == {"porosity", "gas_velocity", "pressure", "momentum_source"},
          f"gas cell arrays {arrays}")
    with h5py.File(snapshot_files(run_dir)[-1], "r") as f:
        nx, ny = int(f["grid"].attrs["nx"]), int(f["grid"].attrs["ny"])
        width, height = f["grid"].attrs["width_m"], f["grid"].attrs["height_m"]
        porosity = f["gas/porosity"][...].ravel()
        velocity = f["gas/gas_velocity"][...].reshape(-1, 2)
    gas = fetch_merged(reader, times[-1])
    check(gas.GetNumberOfCells() == nx * ny, f"gas has {gas.GetNumberOfCells()} cells")
    check(numpy.allclose(gas.GetBounds()[:4], [0, width, 0, height]),
          f"gas bounds {gas.GetBounds()}")
    check(numpy.array_equal(gas.CellData["porosity"], porosity), "porosity differs from h5py")
    read_velocity = numpy.asarray(gas.CellData["gas_velocity"])
    check(read_velocity.shape == (nx * ny, 3), f"gas_velocity shape {read_velocity.shape}")
    check(numpy.array_equal(read_velocity[:, :2], velocity) and not read_velocity[:, 2].any(),
          "gas_velocity differs from h5py")
    return reader


def check_particles(run_dir, times):
    reader = open_index(run_dir / "particles.xdmf", times)
    arrays = set(reader.PointArrayStatus)
    check(arrays == {"velocity", "spin", "diameter", "species", "origin", "id"},
          f"particle arrays {arrays}")
    for time, file in zip(times, snapshot_files(run_dir)):
        with h5py.File(file, "r") as f:
            ids = f["particles/id"][...]
            position = f["particles/position"][...]
            species = f["particles/species"][...]
        particles = fetch_merged(reader, time)
        count = particles.GetNumberOfPoints()
        if not check(count == len(ids), f"t = {time}: {count} particles, h5py {len(ids)}"):
            continue
        if count == 0:
            continue
        check(particles.GetNumberOfCells() == count, f"t = {time}: not one cell per particle")
        check(numpy.array_equal(particles.Points[:, :2], position), f"t = {time}: positions")
        check(numpy.array_equal(particles.PointData["id"], ids), f"t = {time}: ids")
        check(numpy.array_equal(particles.PointData["species"], species), f"t = {time}: species")
    return reader


def render(source, time, domain, association, array, file_name, point_size=None,
           categories=None):
    """A picture of the whole riser, upright, with the colour legend to its right."""
    width, height = domain
    view = simple.CreateRenderView()
    view.ViewSize = [340, 900]
    view.ViewTime = time
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    display = simple.Show(source, view)
    if point_size is None:
        display.Representation = "Surface"
    else:
        display.Representation = "Points"
        display.PointSize = point_size
        display.RenderPointsAsSpheres = 1
    simple.ColorBy(display, (association, array))
    colours = simple.GetColorTransferFunction(array)
    if categories:
        colours.InterpretValuesAsCategories = 1
        colours.Annotations = [str(value) for pair in enumerate(categories) for value in pair]
        colours.IndexedColors = [0.1, 0.3, 0.9, 0.9, 0.2, 0.1][: 3 * len(categories)]
    else:
        display.RescaleTransferFunctionToDataRange(True, False)
    bar = simple.GetScalarBar(colours, view)
    bar.Title = array
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    display.SetScalarBarVisibility(view, True)
    # Parallel projection onto the x-y plane; the riser fills the height, left of the legend.
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.53 * height
    half_view_width = view.CameraParallelScale * view.ViewSize[0] / view.ViewSize[1]
    centre = [half_view_width - 0.15 * width, 0.5 * height]
    view.CameraFocalPoint = centre + [0]
    view.CameraPosition = centre + [1]
    view.CameraViewUp = [0, 1, 0]
    simple.SaveScreenshot(file_name, view)
    simple.Delete(view)


def riser_is_drawn(file_name):
    """The left half of the picture, where the riser is, is not mostly background and has
    shades (particles of two colours on white, or a porosity gradient)."""
    reader = vtkPNGReader()
    reader.SetFileName(file_name)
    reader.Update()
    columns, rows, _ = reader.GetOutput().GetDimensions()
    pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3]
    left = pixels.reshape(rows, columns, 3)[:, : columns // 2].reshape(-1, 3)
    coloured = numpy.any(left != 255, axis=1).mean()
    return coloured > 0.05 and len(numpy.unique(left, axis=0)) > 8


def check_run_dir(run_dir):
    times = []
    for file in snapshot_files(run_dir):
        with h5py.File(file, "r") as f:
            times.append(float(f.attrs["time_s"]))
            domain = (f.attrs["domain_width_m"], f.attrs["domain_height_m"])
            species_names = [name.decode() for name in f["species_names"][...]]
    gas = check_gas(run_dir, times)
    particles = check_particles(run_dir, times)
    render(particles, times[-1], domain, "POINTS", "species", "particles_species.png",
           point_size=4, categories=species_names)
    render(gas, times[-1], domain, "CELLS", "porosity", "gas_porosity.png")
    for picture in ("particles_species.png", "gas_porosity.png"):
        check(riser_is_drawn(picture), f"{picture} does not show the riser")
    return times


def main():
    if sys.argv[1] == "--run-dir":
        times = check_run_dir(pathlib.Path(sys.argv[2]))
    else:
        with tempfile.TemporaryDirectory() as directory:
            run_dir = pathlib.Path(directory) / "run"
            subprocess.run([sys.argv[1], str(run_dir)], check=True)
            times = check_run_dir(run_dir)
    for failure in failures:
        print("FAILED:", failure)
    print(f"check_paraview: {len(times)} time steps, {len(failures)} failures; "
          f"pictures in {pathlib.Path.cwd()}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

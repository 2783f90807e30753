"""Reads the files written by test_field_io back with NumPy and VTK's own XML reader.

Usage: read_fields.py FILE.npy FILE.vti

Prints one fact per line, space-separated, for the C++ test to parse:
  npy_shape NX NY
  npy_dtype DTYPE
  npy_fortran 0|1
  npy_value I J VALUE            (every element, VALUE as repr(float))
  vti_dims NX NY NZ
  vti_origin X Y Z
  vti_spacing DX DY DZ
  vti_arrays NAME...             (point-data array names, in file order)
  vti_scalars NAME               (the active scalars)
  vti_tuples NAME COUNT COMPONENTS
  vti_point I J ID X Y Z         (VTK's point id and coordinates of grid index (i, j))
  vti_value NAME I J VALUE       (looked up by VTK's point id i + nx*j)
  done
Exits with status 3 and a line "import_error ..." if numpy or vtk cannot be imported, and with
status 4 if the VTK reader reports an error.
"""

import sys


def main():
    try:
        import numpy as np
        from vtkmodules.vtkCommonCore import vtkCommand
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader
        from vtkmodules.util.numpy_support import vtk_to_numpy
    except ImportError as error:
        print("import_error %s (interpreter %s)" % (error, sys.executable))
        return 3

    npy_path, vti_path = sys.argv[1], sys.argv[2]

    array = np.load(npy_path, allow_pickle=False)
    print("npy_shape %s" % " ".join(str(n) for n in array.shape))
    print("npy_dtype %s" % array.dtype.str)
    print("npy_fortran %d" % (1 if np.isfortran(array) else 0))
    for (i, j), value in np.ndenumerate(array):
        print("npy_value %d %d %r" % (i, j, float(value)))

    reader = vtkXMLImageDataReader()
    errors = []
    reader.AddObserver(vtkCommand.ErrorEvent, lambda obj, event: errors.append(event))
    reader.SetFileName(vti_path)
    reader.Update()
    if errors or reader.GetErrorCode() != 0:
        print("vtk_error reader reported %d error(s), code %d" % (len(errors), reader.GetErrorCode()))
        return 4
    image = reader.GetOutput()
    nx, ny, nz = image.GetDimensions()
    print("vti_dims %d %d %d" % (nx, ny, nz))
    print("vti_origin %r %r %r" % tuple(image.GetOrigin()))
    print("vti_spacing %r %r %r" % tuple(image.GetSpacing()))
    point_data = image.GetPointData()
    names = [point_data.GetArrayName(k) for k in range(point_data.GetNumberOfArrays())]
    print("vti_arrays %s" % " ".join(names))
    scalars = point_data.GetScalars()
    print("vti_scalars %s" % (scalars.GetName() if scalars is not None else "-"))
    for name in names:
        vtk_array = point_data.GetArray(name)
        print("vti_tuples %s %d %d" % (name, vtk_array.GetNumberOfTuples(),
                                       vtk_array.GetNumberOfComponents()))
        values = vtk_to_numpy(vtk_array)
        for j in range(ny):
            for i in range(nx):
                point_id = i + nx * j
                print("vti_value %s %d %d %r" % (name, i, j, float(values[point_id])))
    for j in range(ny):
        for i in range(nx):
            point_id = image.ComputePointId([i, j, 0])
            print("vti_point %d %d %d %r %r %r" % ((i, j, point_id) + tuple(image.GetPoint(point_id))))
    print("done")
    return 0


if __name__ == "__main__":
    sys.exit(main())

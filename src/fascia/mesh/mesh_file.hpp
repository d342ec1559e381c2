#pragma once
/// @file
/// Reading meshes from files: one dispatcher per mesh type that chooses the reader by the file's
/// extension (case-insensitive), and the readers themselves.
///
/// | extension | surface (TriangleMesh)              | volume (VolumeMesh)                      | reader                  |
/// |-----------|-------------------------------------|------------------------------------------|-------------------------|
/// | .msh      | triangles (type 2)                  | tetrahedra (4) or hexahedra (5)          | gmsh_reader (own)       |
/// | .stl      | all facets, ASCII or binary         | —                                        | stl_reader (own)        |
/// | .obj      | all faces, polygons triangulated    | —                                        | obj_reader (own)        |
/// | .vtk      | POLYDATA POLYGONS or grid triangles | UNSTRUCTURED_GRID tets (10) / hexes (12) | vtk_legacy_reader (own) |
/// | .vtu      | triangles (5), polygons, quads      | tetrahedra (10) or hexahedra (12)        | vtu_reader (own)        |
///
/// Every reader scales the coordinates by `metres_per_unit` and throws MeshFileError (a
/// std::invalid_argument) whose message starts with the path, and ":line" where the parser knows
/// it, for a missing file, a malformed one, or one without the wanted elements; no reader prints
/// anything. Volume meshes come back as read_gmsh returns them: unused nodes dropped,
/// tetrahedra oriented positively, validated (validate_mesh). Surfaces come back with
/// bit-identical nodes merged (STL stores each facet's corners), unused nodes dropped, the file's
/// orientation kept, validated (validate_triangle_mesh); call orient_outward before
/// SurfaceQuery::is_inside if the file's orientation may be inconsistent.

#include <string>

#include "fascia/mesh/mesh_file_error.hpp"
#include "fascia/mesh/triangle_mesh.hpp"
#include "fascia/mesh/volume_mesh.hpp"

namespace fascia {

/// ".msh, .stl, .obj, .vtk, .vtu" (surfaces) and ".msh, .vtk, .vtu" (volumes), for messages.
std::string surface_mesh_extensions();
std::string volume_mesh_extensions();

/// Reads the triangles of a surface mesh file, chosen by extension (table above). An unknown
/// extension is a MeshFileError that lists the accepted ones.
TriangleMesh read_surface_mesh(const std::string& path, double metres_per_unit = 1.0);

/// Reads the elements of `kind` of a volume mesh file, chosen by extension (table above). An
/// unknown extension, or a surface-only one (.stl, .obj), is a MeshFileError that lists the
/// accepted ones.
VolumeMesh read_volume_mesh(const std::string& path, ElementKind kind, double metres_per_unit = 1.0);

// ---- The readers behind the dispatchers (gmsh: see gmsh_reader.hpp). ------------------------

/// STL, binary or ASCII (one or more solids); the file is binary when its size is the one its
/// facet count announces (stl_reader.cpp). Facet normals are not used: the corners' order gives
/// the orientation. Errors name the line (ASCII) or the facet (binary).
TriangleMesh read_stl_surface(const std::string& path, double metres_per_unit = 1.0);
TriangleMesh parse_stl_surface(const std::string& bytes, const std::string& name, double metres_per_unit = 1.0);

/// Wavefront OBJ: vertices and polygon faces (1-based or relative indices, v/vt/vn corners),
/// polygons split into triangles, concave ones included (polygon_triangulation.hpp); every group
/// and object joined; texture coordinates, normals, materials, points and lines not used.
/// Errors name the line.
TriangleMesh read_obj_surface(const std::string& path, double metres_per_unit = 1.0);
TriangleMesh parse_obj_surface(const std::string& text, const std::string& name, double metres_per_unit = 1.0);

/// Legacy VTK, ASCII (versions up to 4.2 and 5.1): UNSTRUCTURED_GRID or POLYDATA.
VolumeMesh read_vtk_legacy_volume(const std::string& path, ElementKind kind, double metres_per_unit = 1.0);
TriangleMesh read_vtk_legacy_surface(const std::string& path, double metres_per_unit = 1.0);
/// The same from text (`name` is used in messages).
VolumeMesh parse_vtk_legacy_volume(const std::string& text, const std::string& name, ElementKind kind,
                                   double metres_per_unit = 1.0);
TriangleMesh parse_vtk_legacy_surface(const std::string& text, const std::string& name, double metres_per_unit = 1.0);

/// VTK XML UnstructuredGrid (.vtu): every Piece; DataArrays in ASCII or inline base64 binary
/// (uncompressed, little-endian, header UInt32 or UInt64). Compressed files and appended data
/// are MeshFileErrors that say so.
VolumeMesh read_vtu_volume(const std::string& path, ElementKind kind, double metres_per_unit = 1.0);
TriangleMesh read_vtu_surface(const std::string& path, double metres_per_unit = 1.0);
/// The same from text (`name` is used in messages).
VolumeMesh parse_vtu_volume(const std::string& text, const std::string& name, ElementKind kind,
                            double metres_per_unit = 1.0);
TriangleMesh parse_vtu_surface(const std::string& text, const std::string& name, double metres_per_unit = 1.0);

}  // namespace fascia

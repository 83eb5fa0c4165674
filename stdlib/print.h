// Pictures of the session (`Print "x.png";`, `-o x.png`, the REPL's `.print`): the
// options read into the renderer's settings (post/render) and the scene made of the
// geometry, the mesh and the visible views.
#pragma once
#include <string>

namespace geovm::stdlib {

class Session;

// Whether `path` names a picture (.png, .svg, .pdf, .eps, .ps) rather than a mesh file.
bool isPicturePath(const std::string& path);
// Whether `path` names a picture format Gmsh prints and geovm does not (GIF, JPEG...).
bool isUnsupportedPicturePath(const std::string& path);
// Throws the ScriptError Print gives for `path` (named as given) when it is no picture
// format geovm writes: GIF, JPEG, MPEG... ("not supported"), or an unknown extension.
void checkPicturePath(const std::string& path);
// Draws the session into `path` (its format from the extension) with Gmsh's options:
// General.* camera, lights and background, Geometry.*, Mesh.*, View[i].*, Print.*
// (Print.Quality = 1: the quality picture instead). Throws ScriptError.
// `format` ("png", "svg", "pdf", "eps"), when given, overrides the extension (-format).
void printPicture(Session& s, const std::string& path, const std::string& format = "");

}  // namespace geovm::stdlib

// The camera of a picture, as Gmsh's default orthographic view: the model's bounding box
// fitted in the picture with General.DisplayBorderFactor around it, centred on its
// centre of gravity, turned by the trackball quaternion (General.Trackball) or the
// Euler angles General.RotationX/Y/Z, scaled by General.ScaleX/Y/Z and shifted by
// General.TranslationX/Y/Z; General.Orthographic = 0 gives Gmsh's perspective. Pixels count from
// the top-left corner; depth grows toward the viewer.
#pragma once

namespace geovm::post::render {

struct CameraSettings {
  double min[3] = {0, 0, 0}, max[3] = {1, 1, 1};  // the model's bounding box
  bool trackball = true;
  double quaternion[4] = {0, 0, 0, 1};
  double rotation[3] = {0, 0, 0};  // degrees
  double scale[3] = {1, 1, 1};
  double translation[3] = {0, 0, 0};
  bool rotationCenterCg = true;
  double rotationCenter[3] = {0, 0, 0};
  double borderFactor = 0.2;
  bool orthographic = true;  // General.Orthographic; else Gmsh's perspective frustum
  double clipFactor = 5;     // General.ClipFactor (the frustum's near plane)
  double tolerance = 1e-8;   // Geometry.Tolerance: flat boxes are widened as Gmsh does
  int width = 800, height = 600;
};

class Camera {
 public:
  explicit Camera(const CameraSettings& s);
  // Pixel position (x right, y down) and depth of a model point.
  void project(const double* p, double& x, double& y, double& z) const;
  void project(const float* p, float out[3]) const;
  // A model direction in eye coordinates (for the lights), not normalised.
  void rotate(const double* v, double* out) const;
  // The screen direction (x right, y up) of model axis i (0, 1, 2): the rotation's column.
  void axis(int i, double& x, double& y) const { x = rot_[0][i], y = rot_[1][i]; }
  int width() const { return w_; }
  int height() const { return h_; }
  // Model units per pixel (for arrows and glyphs sized in pixels).
  double pixelSize() const { return px_; }

 private:
  double m_[3][4];  // model -> eye (rotation, scale, translation)
  double rot_[3][3];
  double vx0_, vy0_, sx_, sy_, px_;
  // Perspective: eye x, y shrink by near / (near - z) about the centre of gravity.
  bool persp_ = false;
  double near_ = 1, cg_[2] = {0, 0};
  int w_, h_;
};

}  // namespace geovm::post::render

#pragma once
// Internal: the GL part of the bridge, kept in its own translation unit because VTK's GLEW
// header and Qt's OpenGL headers cannot be included together.
class vtkGenericOpenGLRenderWindow;

namespace exo::widgets {
/// Copies VTK's display framebuffer (w × h device pixels) into the bound Qt FBO `qtFbo` and
/// forces its alpha to 1, going through VTK's GL state cache so VTK's view of the state stays
/// correct. Must run with the widget's context current (inside paintGL).
void blitVtkToFramebuffer(vtkGenericOpenGLRenderWindow* window, unsigned qtFbo, int w, int h);
}  // namespace exo::widgets

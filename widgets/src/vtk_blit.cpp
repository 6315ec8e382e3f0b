#include "vtk_blit.hpp"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtk_glew.h>

namespace exo::widgets {

void blitVtkToFramebuffer(vtkGenericOpenGLRenderWindow* window, unsigned qtFbo, int w, int h) {
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, qtFbo);
  GLenum buf = GL_COLOR_ATTACHMENT0;
  state->vtkglDrawBuffers(1, &buf);
  state->vtkglDisable(GL_SCISSOR_TEST);
  window->BlitDisplayFramebuffer(0, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  // Qt composes the widget with its alpha channel: make it opaque.
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  state->vtkglClearColor(0, 0, 0, 1);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->PopFramebufferBindings();
}

}  // namespace exo::widgets

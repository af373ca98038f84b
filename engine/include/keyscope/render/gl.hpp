#pragma once
// The one OpenGL function table of KeyScope: the renderer and the Dear ImGui OpenGL3 backend both
// call GL through it, and load_gl() fills it from a get-proc-address function the caller passes:
// glfwGetProcAddress for a window, OSMesaGetProcAddress offscreen. Nothing links libGL's or
// libOSMesa's gl* symbols directly, so the two libraries never clash: each context's functions
// come from the loader of that context only.
//
// Include this header instead of any system GL header. It declares the GL 3.3 core types and
// constants (GL/glcorearb.h, no prototypes) and maps every glXxx name used to the table.
#if defined(__gl_h_) && !defined(KEYSCOPE_GL_HPP_GUARDS_GL_H)
#error "include keyscope/render/gl.hpp before (instead of) GL/gl.h"
#endif
#ifdef GL_GLEXT_PROTOTYPES
#error "keyscope/render/gl.hpp maps gl* to its table; do not ask GL headers for prototypes"
#endif
#include <GL/glcorearb.h>
// Later includes of GL/gl.h (osmesa.h, glfw3.h without GLFW_INCLUDE_NONE) become no-ops, so no
// header declares the real gl* prototypes next to the table's names.
#define __gl_h_
#define __GL_H__
#define KEYSCOPE_GL_HPP_GUARDS_GL_H
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif

#include <string>

namespace keyscope::render {

using GlProc = void (*)();
// glfwGetProcAddress and OSMesaGetProcAddress both have this signature.
using GetProcAddress = GlProc (*)(const char* name);

// The functions KeyScope uses: type, name, required (a missing required one fails load_gl).
// clang-format off
#define KEYSCOPE_GL_FUNCTIONS(X) \
  X(PFNGLACTIVETEXTUREPROC, glActiveTexture, true) \
  X(PFNGLATTACHSHADERPROC, glAttachShader, true) \
  X(PFNGLBINDATTRIBLOCATIONPROC, glBindAttribLocation, true) \
  X(PFNGLBINDBUFFERPROC, glBindBuffer, true) \
  X(PFNGLBINDBUFFERBASEPROC, glBindBufferBase, true) \
  X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer, true) \
  X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer, true) \
  X(PFNGLBINDSAMPLERPROC, glBindSampler, true) \
  X(PFNGLBINDTEXTUREPROC, glBindTexture, true) \
  X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray, true) \
  X(PFNGLBLENDEQUATIONPROC, glBlendEquation, true) \
  X(PFNGLBLENDEQUATIONSEPARATEPROC, glBlendEquationSeparate, true) \
  X(PFNGLBLENDFUNCPROC, glBlendFunc, true) \
  X(PFNGLBLENDFUNCSEPARATEPROC, glBlendFuncSeparate, true) \
  X(PFNGLBLITFRAMEBUFFERPROC, glBlitFramebuffer, true) \
  X(PFNGLBUFFERDATAPROC, glBufferData, true) \
  X(PFNGLBUFFERSUBDATAPROC, glBufferSubData, true) \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, glCheckFramebufferStatus, true) \
  X(PFNGLCLEARPROC, glClear, true) \
  X(PFNGLCLEARCOLORPROC, glClearColor, true) \
  X(PFNGLCLEARDEPTHPROC, glClearDepth, true) \
  X(PFNGLCLEARSTENCILPROC, glClearStencil, true) \
  X(PFNGLCLIPCONTROLPROC, glClipControl, false) \
  X(PFNGLCOLORMASKPROC, glColorMask, true) \
  X(PFNGLCOMPILESHADERPROC, glCompileShader, true) \
  X(PFNGLCREATEPROGRAMPROC, glCreateProgram, true) \
  X(PFNGLCREATESHADERPROC, glCreateShader, true) \
  X(PFNGLCULLFACEPROC, glCullFace, true) \
  X(PFNGLDELETEBUFFERSPROC, glDeleteBuffers, true) \
  X(PFNGLDELETEFRAMEBUFFERSPROC, glDeleteFramebuffers, true) \
  X(PFNGLDELETEPROGRAMPROC, glDeleteProgram, true) \
  X(PFNGLDELETERENDERBUFFERSPROC, glDeleteRenderbuffers, true) \
  X(PFNGLDELETESHADERPROC, glDeleteShader, true) \
  X(PFNGLDELETETEXTURESPROC, glDeleteTextures, true) \
  X(PFNGLDELETEVERTEXARRAYSPROC, glDeleteVertexArrays, true) \
  X(PFNGLDEPTHFUNCPROC, glDepthFunc, true) \
  X(PFNGLDEPTHMASKPROC, glDepthMask, true) \
  X(PFNGLDETACHSHADERPROC, glDetachShader, true) \
  X(PFNGLDISABLEPROC, glDisable, true) \
  X(PFNGLDISABLEVERTEXATTRIBARRAYPROC, glDisableVertexAttribArray, true) \
  X(PFNGLDRAWARRAYSPROC, glDrawArrays, true) \
  X(PFNGLDRAWARRAYSINSTANCEDPROC, glDrawArraysInstanced, true) \
  X(PFNGLDRAWBUFFERPROC, glDrawBuffer, true) \
  X(PFNGLDRAWBUFFERSPROC, glDrawBuffers, true) \
  X(PFNGLDRAWELEMENTSPROC, glDrawElements, true) \
  X(PFNGLDRAWELEMENTSBASEVERTEXPROC, glDrawElementsBaseVertex, true) \
  X(PFNGLDRAWELEMENTSINSTANCEDPROC, glDrawElementsInstanced, true) \
  X(PFNGLENABLEPROC, glEnable, true) \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray, true) \
  X(PFNGLFINISHPROC, glFinish, true) \
  X(PFNGLFLUSHPROC, glFlush, true) \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer, true) \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, glFramebufferTexture2D, true) \
  X(PFNGLFRONTFACEPROC, glFrontFace, true) \
  X(PFNGLGENBUFFERSPROC, glGenBuffers, true) \
  X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers, true) \
  X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers, true) \
  X(PFNGLGENTEXTURESPROC, glGenTextures, true) \
  X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays, true) \
  X(PFNGLGENERATEMIPMAPPROC, glGenerateMipmap, true) \
  X(PFNGLGETATTRIBLOCATIONPROC, glGetAttribLocation, true) \
  X(PFNGLGETERRORPROC, glGetError, true) \
  X(PFNGLGETFLOATVPROC, glGetFloatv, true) \
  X(PFNGLGETINTEGERVPROC, glGetIntegerv, true) \
  X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog, true) \
  X(PFNGLGETPROGRAMIVPROC, glGetProgramiv, true) \
  X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog, true) \
  X(PFNGLGETSHADERIVPROC, glGetShaderiv, true) \
  X(PFNGLGETSTRINGPROC, glGetString, true) \
  X(PFNGLGETSTRINGIPROC, glGetStringi, true) \
  X(PFNGLGETUNIFORMBLOCKINDEXPROC, glGetUniformBlockIndex, true) \
  X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation, true) \
  X(PFNGLISENABLEDPROC, glIsEnabled, true) \
  X(PFNGLISPROGRAMPROC, glIsProgram, true) \
  X(PFNGLLINEWIDTHPROC, glLineWidth, true) \
  X(PFNGLLINKPROGRAMPROC, glLinkProgram, true) \
  X(PFNGLPIXELSTOREIPROC, glPixelStorei, true) \
  X(PFNGLPOLYGONMODEPROC, glPolygonMode, true) \
  X(PFNGLPOLYGONOFFSETPROC, glPolygonOffset, true) \
  X(PFNGLREADBUFFERPROC, glReadBuffer, true) \
  X(PFNGLREADPIXELSPROC, glReadPixels, true) \
  X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage, true) \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, glRenderbufferStorageMultisample, true) \
  X(PFNGLSCISSORPROC, glScissor, true) \
  X(PFNGLSHADERSOURCEPROC, glShaderSource, true) \
  X(PFNGLSTENCILFUNCPROC, glStencilFunc, true) \
  X(PFNGLSTENCILMASKPROC, glStencilMask, true) \
  X(PFNGLSTENCILOPPROC, glStencilOp, true) \
  X(PFNGLTEXIMAGE2DPROC, glTexImage2D, true) \
  X(PFNGLTEXPARAMETERFPROC, glTexParameterf, true) \
  X(PFNGLTEXPARAMETERIPROC, glTexParameteri, true) \
  X(PFNGLTEXSUBIMAGE2DPROC, glTexSubImage2D, true) \
  X(PFNGLUNIFORM1FPROC, glUniform1f, true) \
  X(PFNGLUNIFORM1IPROC, glUniform1i, true) \
  X(PFNGLUNIFORM2FPROC, glUniform2f, true) \
  X(PFNGLUNIFORM2FVPROC, glUniform2fv, true) \
  X(PFNGLUNIFORM3FPROC, glUniform3f, true) \
  X(PFNGLUNIFORM3FVPROC, glUniform3fv, true) \
  X(PFNGLUNIFORM4FPROC, glUniform4f, true) \
  X(PFNGLUNIFORM4FVPROC, glUniform4fv, true) \
  X(PFNGLUNIFORMBLOCKBINDINGPROC, glUniformBlockBinding, true) \
  X(PFNGLUNIFORMMATRIX3FVPROC, glUniformMatrix3fv, true) \
  X(PFNGLUNIFORMMATRIX4FVPROC, glUniformMatrix4fv, true) \
  X(PFNGLUSEPROGRAMPROC, glUseProgram, true) \
  X(PFNGLVERTEXATTRIBDIVISORPROC, glVertexAttribDivisor, true) \
  X(PFNGLVERTEXATTRIBIPOINTERPROC, glVertexAttribIPointer, true) \
  X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer, true) \
  X(PFNGLVIEWPORTPROC, glViewport, true)
// clang-format on

struct GlFunctionTable {
#define KEYSCOPE_GL_MEMBER(type, name, required) type name##_ = nullptr;
  KEYSCOPE_GL_FUNCTIONS(KEYSCOPE_GL_MEMBER)
#undef KEYSCOPE_GL_MEMBER
};

extern GlFunctionTable gl_table;

// Fills gl_table through get_proc_address for the context current on this thread. Throws
// std::runtime_error naming the first missing required function. Call it again after making a
// context of another kind current (the pointers of one kind do not serve the other).
void load_gl(GetProcAddress get_proc_address);

// True once load_gl succeeded.
bool gl_loaded();

// The shared library that glGetString came from (dladdr), e.g. ".../libOSMesa.so.8" or
// ".../libGLX_mesa.so.0": which library serves the current table. Empty if unknown.
std::string gl_function_origin();

// "4.5 (Core Profile) Mesa 22.3.6" etc., from the current context.
std::string gl_version_string();
std::string gl_renderer_string();

}  // namespace keyscope::render

// clang-format off
#define glActiveTexture (::keyscope::render::gl_table.glActiveTexture_)
#define glAttachShader (::keyscope::render::gl_table.glAttachShader_)
#define glBindAttribLocation (::keyscope::render::gl_table.glBindAttribLocation_)
#define glBindBuffer (::keyscope::render::gl_table.glBindBuffer_)
#define glBindBufferBase (::keyscope::render::gl_table.glBindBufferBase_)
#define glBindFramebuffer (::keyscope::render::gl_table.glBindFramebuffer_)
#define glBindRenderbuffer (::keyscope::render::gl_table.glBindRenderbuffer_)
#define glBindSampler (::keyscope::render::gl_table.glBindSampler_)
#define glBindTexture (::keyscope::render::gl_table.glBindTexture_)
#define glBindVertexArray (::keyscope::render::gl_table.glBindVertexArray_)
#define glBlendEquation (::keyscope::render::gl_table.glBlendEquation_)
#define glBlendEquationSeparate (::keyscope::render::gl_table.glBlendEquationSeparate_)
#define glBlendFunc (::keyscope::render::gl_table.glBlendFunc_)
#define glBlendFuncSeparate (::keyscope::render::gl_table.glBlendFuncSeparate_)
#define glBlitFramebuffer (::keyscope::render::gl_table.glBlitFramebuffer_)
#define glBufferData (::keyscope::render::gl_table.glBufferData_)
#define glBufferSubData (::keyscope::render::gl_table.glBufferSubData_)
#define glCheckFramebufferStatus (::keyscope::render::gl_table.glCheckFramebufferStatus_)
#define glClear (::keyscope::render::gl_table.glClear_)
#define glClearColor (::keyscope::render::gl_table.glClearColor_)
#define glClearDepth (::keyscope::render::gl_table.glClearDepth_)
#define glClearStencil (::keyscope::render::gl_table.glClearStencil_)
#define glClipControl (::keyscope::render::gl_table.glClipControl_)
#define glColorMask (::keyscope::render::gl_table.glColorMask_)
#define glCompileShader (::keyscope::render::gl_table.glCompileShader_)
#define glCreateProgram (::keyscope::render::gl_table.glCreateProgram_)
#define glCreateShader (::keyscope::render::gl_table.glCreateShader_)
#define glCullFace (::keyscope::render::gl_table.glCullFace_)
#define glDeleteBuffers (::keyscope::render::gl_table.glDeleteBuffers_)
#define glDeleteFramebuffers (::keyscope::render::gl_table.glDeleteFramebuffers_)
#define glDeleteProgram (::keyscope::render::gl_table.glDeleteProgram_)
#define glDeleteRenderbuffers (::keyscope::render::gl_table.glDeleteRenderbuffers_)
#define glDeleteShader (::keyscope::render::gl_table.glDeleteShader_)
#define glDeleteTextures (::keyscope::render::gl_table.glDeleteTextures_)
#define glDeleteVertexArrays (::keyscope::render::gl_table.glDeleteVertexArrays_)
#define glDepthFunc (::keyscope::render::gl_table.glDepthFunc_)
#define glDepthMask (::keyscope::render::gl_table.glDepthMask_)
#define glDetachShader (::keyscope::render::gl_table.glDetachShader_)
#define glDisable (::keyscope::render::gl_table.glDisable_)
#define glDisableVertexAttribArray (::keyscope::render::gl_table.glDisableVertexAttribArray_)
#define glDrawArrays (::keyscope::render::gl_table.glDrawArrays_)
#define glDrawArraysInstanced (::keyscope::render::gl_table.glDrawArraysInstanced_)
#define glDrawBuffer (::keyscope::render::gl_table.glDrawBuffer_)
#define glDrawBuffers (::keyscope::render::gl_table.glDrawBuffers_)
#define glDrawElements (::keyscope::render::gl_table.glDrawElements_)
#define glDrawElementsBaseVertex (::keyscope::render::gl_table.glDrawElementsBaseVertex_)
#define glDrawElementsInstanced (::keyscope::render::gl_table.glDrawElementsInstanced_)
#define glEnable (::keyscope::render::gl_table.glEnable_)
#define glEnableVertexAttribArray (::keyscope::render::gl_table.glEnableVertexAttribArray_)
#define glFinish (::keyscope::render::gl_table.glFinish_)
#define glFlush (::keyscope::render::gl_table.glFlush_)
#define glFramebufferRenderbuffer (::keyscope::render::gl_table.glFramebufferRenderbuffer_)
#define glFramebufferTexture2D (::keyscope::render::gl_table.glFramebufferTexture2D_)
#define glFrontFace (::keyscope::render::gl_table.glFrontFace_)
#define glGenBuffers (::keyscope::render::gl_table.glGenBuffers_)
#define glGenFramebuffers (::keyscope::render::gl_table.glGenFramebuffers_)
#define glGenRenderbuffers (::keyscope::render::gl_table.glGenRenderbuffers_)
#define glGenTextures (::keyscope::render::gl_table.glGenTextures_)
#define glGenVertexArrays (::keyscope::render::gl_table.glGenVertexArrays_)
#define glGenerateMipmap (::keyscope::render::gl_table.glGenerateMipmap_)
#define glGetAttribLocation (::keyscope::render::gl_table.glGetAttribLocation_)
#define glGetError (::keyscope::render::gl_table.glGetError_)
#define glGetFloatv (::keyscope::render::gl_table.glGetFloatv_)
#define glGetIntegerv (::keyscope::render::gl_table.glGetIntegerv_)
#define glGetProgramInfoLog (::keyscope::render::gl_table.glGetProgramInfoLog_)
#define glGetProgramiv (::keyscope::render::gl_table.glGetProgramiv_)
#define glGetShaderInfoLog (::keyscope::render::gl_table.glGetShaderInfoLog_)
#define glGetShaderiv (::keyscope::render::gl_table.glGetShaderiv_)
#define glGetString (::keyscope::render::gl_table.glGetString_)
#define glGetStringi (::keyscope::render::gl_table.glGetStringi_)
#define glGetUniformBlockIndex (::keyscope::render::gl_table.glGetUniformBlockIndex_)
#define glGetUniformLocation (::keyscope::render::gl_table.glGetUniformLocation_)
#define glIsEnabled (::keyscope::render::gl_table.glIsEnabled_)
#define glIsProgram (::keyscope::render::gl_table.glIsProgram_)
#define glLineWidth (::keyscope::render::gl_table.glLineWidth_)
#define glLinkProgram (::keyscope::render::gl_table.glLinkProgram_)
#define glPixelStorei (::keyscope::render::gl_table.glPixelStorei_)
#define glPolygonMode (::keyscope::render::gl_table.glPolygonMode_)
#define glPolygonOffset (::keyscope::render::gl_table.glPolygonOffset_)
#define glReadBuffer (::keyscope::render::gl_table.glReadBuffer_)
#define glReadPixels (::keyscope::render::gl_table.glReadPixels_)
#define glRenderbufferStorage (::keyscope::render::gl_table.glRenderbufferStorage_)
#define glRenderbufferStorageMultisample (::keyscope::render::gl_table.glRenderbufferStorageMultisample_)
#define glScissor (::keyscope::render::gl_table.glScissor_)
#define glShaderSource (::keyscope::render::gl_table.glShaderSource_)
#define glStencilFunc (::keyscope::render::gl_table.glStencilFunc_)
#define glStencilMask (::keyscope::render::gl_table.glStencilMask_)
#define glStencilOp (::keyscope::render::gl_table.glStencilOp_)
#define glTexImage2D (::keyscope::render::gl_table.glTexImage2D_)
#define glTexParameterf (::keyscope::render::gl_table.glTexParameterf_)
#define glTexParameteri (::keyscope::render::gl_table.glTexParameteri_)
#define glTexSubImage2D (::keyscope::render::gl_table.glTexSubImage2D_)
#define glUniform1f (::keyscope::render::gl_table.glUniform1f_)
#define glUniform1i (::keyscope::render::gl_table.glUniform1i_)
#define glUniform2f (::keyscope::render::gl_table.glUniform2f_)
#define glUniform2fv (::keyscope::render::gl_table.glUniform2fv_)
#define glUniform3f (::keyscope::render::gl_table.glUniform3f_)
#define glUniform3fv (::keyscope::render::gl_table.glUniform3fv_)
#define glUniform4f (::keyscope::render::gl_table.glUniform4f_)
#define glUniform4fv (::keyscope::render::gl_table.glUniform4fv_)
#define glUniformBlockBinding (::keyscope::render::gl_table.glUniformBlockBinding_)
#define glUniformMatrix3fv (::keyscope::render::gl_table.glUniformMatrix3fv_)
#define glUniformMatrix4fv (::keyscope::render::gl_table.glUniformMatrix4fv_)
#define glUseProgram (::keyscope::render::gl_table.glUseProgram_)
#define glVertexAttribDivisor (::keyscope::render::gl_table.glVertexAttribDivisor_)
#define glVertexAttribIPointer (::keyscope::render::gl_table.glVertexAttribIPointer_)
#define glVertexAttribPointer (::keyscope::render::gl_table.glVertexAttribPointer_)
#define glViewport (::keyscope::render::gl_table.glViewport_)
// clang-format on

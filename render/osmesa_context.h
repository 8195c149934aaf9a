// An offscreen OpenGL core-profile context on Mesa's OSMesa (llvmpipe): no X server, no GPU.
// It owns the RGBA framebuffer and the table of GL entry points loaded with OSMesaGetProcAddress.
#pragma once

#include <GL/glcorearb.h>

#include <cstdint>
#include <string>
#include <vector>

namespace swarm3d::render {

// the GL functions the renderer uses: (pointer type, member name, GL symbol)
#define SWARM3D_GL_FUNCTIONS(X)                                                    \
  X(PFNGLGETSTRINGPROC, GetString, glGetString)                                    \
  X(PFNGLGETINTEGERVPROC, GetIntegerv, glGetIntegerv)                              \
  X(PFNGLGETERRORPROC, GetError, glGetError)                                       \
  X(PFNGLVIEWPORTPROC, Viewport, glViewport)                                       \
  X(PFNGLSCISSORPROC, Scissor, glScissor)                                          \
  X(PFNGLCLEARCOLORPROC, ClearColor, glClearColor)                                 \
  X(PFNGLCLEARPROC, Clear, glClear)                                                \
  X(PFNGLENABLEPROC, Enable, glEnable)                                             \
  X(PFNGLDISABLEPROC, Disable, glDisable)                                          \
  X(PFNGLBLENDFUNCPROC, BlendFunc, glBlendFunc)                                    \
  X(PFNGLDEPTHMASKPROC, DepthMask, glDepthMask)                                    \
  X(PFNGLDEPTHFUNCPROC, DepthFunc, glDepthFunc)                                    \
  X(PFNGLLINEWIDTHPROC, LineWidth, glLineWidth)                                    \
  X(PFNGLFINISHPROC, Finish, glFinish)                                             \
  X(PFNGLFLUSHPROC, Flush, glFlush)                                                \
  X(PFNGLDRAWARRAYSPROC, DrawArrays, glDrawArrays)                                 \
  X(PFNGLDRAWARRAYSINSTANCEDPROC, DrawArraysInstanced, glDrawArraysInstanced)      \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays, glGenVertexArrays)                  \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray, glBindVertexArray)                  \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays, glDeleteVertexArrays)         \
  X(PFNGLGENBUFFERSPROC, GenBuffers, glGenBuffers)                                 \
  X(PFNGLBINDBUFFERPROC, BindBuffer, glBindBuffer)                                 \
  X(PFNGLBUFFERDATAPROC, BufferData, glBufferData)                                 \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers, glDeleteBuffers)                        \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray,                     \
    glEnableVertexAttribArray)                                                     \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer, glVertexAttribPointer)      \
  X(PFNGLVERTEXATTRIBDIVISORPROC, VertexAttribDivisor, glVertexAttribDivisor)      \
  X(PFNGLCREATESHADERPROC, CreateShader, glCreateShader)                           \
  X(PFNGLSHADERSOURCEPROC, ShaderSource, glShaderSource)                           \
  X(PFNGLCOMPILESHADERPROC, CompileShader, glCompileShader)                        \
  X(PFNGLGETSHADERIVPROC, GetShaderiv, glGetShaderiv)                              \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog, glGetShaderInfoLog)               \
  X(PFNGLDELETESHADERPROC, DeleteShader, glDeleteShader)                           \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram, glCreateProgram)                        \
  X(PFNGLATTACHSHADERPROC, AttachShader, glAttachShader)                           \
  X(PFNGLLINKPROGRAMPROC, LinkProgram, glLinkProgram)                              \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv, glGetProgramiv)                           \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog, glGetProgramInfoLog)            \
  X(PFNGLUSEPROGRAMPROC, UseProgram, glUseProgram)                                 \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram, glDeleteProgram)                        \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation, glGetUniformLocation)         \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv, glUniformMatrix4fv)               \
  X(PFNGLUNIFORM3FPROC, Uniform3f, glUniform3f)                                    \
  X(PFNGLUNIFORM1IPROC, Uniform1i, glUniform1i)                                    \
  X(PFNGLUNIFORM1FPROC, Uniform1f, glUniform1f)                                    \
  X(PFNGLUNIFORM2FPROC, Uniform2f, glUniform2f)                                    \
  X(PFNGLUNIFORM4FPROC, Uniform4f, glUniform4f)                                    \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers, glGenFramebuffers)                  \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer, glBindFramebuffer)                  \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers, glDeleteFramebuffers)         \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers, glGenRenderbuffers)               \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer, glBindRenderbuffer)               \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers, glDeleteRenderbuffers)      \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample,       \
    glRenderbufferStorageMultisample)                                              \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer,                     \
    glFramebufferRenderbuffer)                                                     \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus, glCheckFramebufferStatus) \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer, glBlitFramebuffer)                  \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate, glBlendFuncSeparate)            \
  X(PFNGLGENTEXTURESPROC, GenTextures, glGenTextures)                              \
  X(PFNGLBINDTEXTUREPROC, BindTexture, glBindTexture)                              \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures, glDeleteTextures)                     \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D, glTexImage2D)                                 \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri, glTexParameteri)                        \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture, glActiveTexture)                        \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D, glFramebufferTexture2D)

/// Entry points of the current GL context, loaded once per context.
struct GlApi {
#define SWARM3D_GL_MEMBER(type, name, symbol) type name = nullptr;
  SWARM3D_GL_FUNCTIONS(SWARM3D_GL_MEMBER)
#undef SWARM3D_GL_MEMBER
};

/// An OSMesa core-profile context (GL 4.5, else 3.3) bound to its own width×height RGBA buffer.
class OsmesaContext {
 public:
  /// Creates and makes current the context; throws std::runtime_error with a clear message.
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  /// Makes this context current on the calling thread; throws when OSMesa refuses.
  void MakeCurrent();
  const GlApi& Gl() const { return gl_; }
  int Width() const { return width_; }
  int Height() const { return height_; }
  /// The GL version string the context reports, e.g. "4.5 (Core Profile) Mesa 22.3.6".
  std::string Version() const;
  /// Waits for GL and copies the framebuffer as top-down RGB rows (3 bytes a pixel) into rgb.
  void ReadRgb(std::vector<uint8_t>& rgb);

 private:
  int width_;
  int height_;
  void* context_ = nullptr;  // OSMesaContext, kept opaque so users need not include osmesa.h
  std::vector<uint8_t> buffer_;  // bottom-up RGBA rows, OSMesa's render target
  GlApi gl_;
};

}  // namespace swarm3d::render

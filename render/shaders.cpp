#include "render/shaders.h"

#include <stdexcept>
#include <string>

namespace swarm3d::render {

namespace {

unsigned Compile(const GlApi& gl, GLenum kind, const char* source, const char* name) {
  const GLuint shader = gl.CreateShader(kind);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl.GetShaderInfoLog(shader, sizeof(log), nullptr, log);
    gl.DeleteShader(shader);
    throw std::runtime_error(std::string("render: shader ") + name + " does not compile: " + log);
  }
  return shader;
}

}  // namespace

unsigned LinkProgram(const GlApi& gl, const char* vs, const char* fs, const char* name) {
  const unsigned v = Compile(gl, GL_VERTEX_SHADER, vs, name);
  const unsigned f = Compile(gl, GL_FRAGMENT_SHADER, fs, name);
  const GLuint program = gl.CreateProgram();
  gl.AttachShader(program, v);
  gl.AttachShader(program, f);
  gl.LinkProgram(program);
  gl.DeleteShader(v);
  gl.DeleteShader(f);
  GLint ok = 0;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl.GetProgramInfoLog(program, sizeof(log), nullptr, log);
    gl.DeleteProgram(program);
    throw std::runtime_error(std::string("render: program ") + name + " does not link: " + log);
  }
  return program;
}

}  // namespace swarm3d::render

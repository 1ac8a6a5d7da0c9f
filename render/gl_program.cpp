#include "render/gl_program.hpp"

#include <stdexcept>
#include <string>

namespace rootdem::render {

namespace {

// Shaders and programs report a failed compile or link the same way: a status flag and a log.
// Throws `failure` with the driver's log when `status` of `object` is not GL_TRUE, deleting it first.
void require_status(GLuint object, GLenum status, PFNGLGETSHADERIVPROC get_status, PFNGLGETSHADERINFOLOGPROC get_log,
                    PFNGLDELETESHADERPROC remove, const std::string& failure) {
  GLint ok = GL_FALSE;
  get_status(object, status, &ok);
  if (ok == GL_TRUE) return;
  char log[2048] = {};
  get_log(object, sizeof log, nullptr, log);
  remove(object);
  throw std::runtime_error(failure + log);
}

GLuint compile(const GlApi& gl, GLenum type, std::string_view source) {
  const GLuint shader = gl.CreateShader(type);
  const GLchar* text = source.data();
  const GLint length = static_cast<GLint>(source.size());
  gl.ShaderSource(shader, 1, &text, &length);
  gl.CompileShader(shader);
  require_status(shader, GL_COMPILE_STATUS, gl.GetShaderiv, gl.GetShaderInfoLog, gl.DeleteShader,
                 std::string(type == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader does not compile: ");
  return shader;
}

}  // namespace

GlProgram::GlProgram(const GlApi& gl, std::string_view vertex_source, std::string_view fragment_source)
    : gl_(gl) {
  const GLuint vs = compile(gl, GL_VERTEX_SHADER, vertex_source);
  GLuint fs = 0;
  try {
    fs = compile(gl, GL_FRAGMENT_SHADER, fragment_source);
  } catch (...) {
    gl.DeleteShader(vs);
    throw;
  }
  id_ = gl.CreateProgram();
  gl.AttachShader(id_, vs);
  gl.AttachShader(id_, fs);
  gl.LinkProgram(id_);
  // Flagged for deletion now; GL frees them with the program.
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  require_status(id_, GL_LINK_STATUS, gl.GetProgramiv, gl.GetProgramInfoLog, gl.DeleteProgram,
                 "shader program does not link: ");
  gl.check("linking a shader program");
}

GlProgram::~GlProgram() { gl_.DeleteProgram(id_); }

GLint GlProgram::uniform(const char* name) const {
  const GLint loc = gl_.GetUniformLocation(id_, name);
  if (loc < 0) throw std::runtime_error(std::string("shader program has no uniform ") + name);
  return loc;
}

}  // namespace rootdem::render

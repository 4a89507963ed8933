// The OpenGL 1.0/1.1 entry points that GLEW does not load, loaded like the rest through the
// current platform's GetProcAddress (OSMesa's, EGL's or GLX's), so that no call depends on which
// libGL the dynamic linker bound: OSMesa's context is invisible to glvnd's libGL, and a GPU's EGL
// context to OSMesa's. Included by gl/gl.h after GL/glew.h: the macros below rename the calls.
#pragma once

#include <GL/glew.h>

namespace onlab::gl {

using ProcLoader = void (*(*)(const char*))();

struct Gl11Table {
    void(GLAPIENTRY* BindTexture)(GLenum, GLuint);
    void(GLAPIENTRY* CullFace)(GLenum);
    void(GLAPIENTRY* DeleteTextures)(GLsizei, const GLuint*);
    void(GLAPIENTRY* Disable)(GLenum);
    void(GLAPIENTRY* DrawArrays)(GLenum, GLint, GLsizei);
    void(GLAPIENTRY* DrawElements)(GLenum, GLsizei, GLenum, const void*);
    void(GLAPIENTRY* Enable)(GLenum);
    void(GLAPIENTRY* Finish)();
    void(GLAPIENTRY* FrontFace)(GLenum);
    void(GLAPIENTRY* GenTextures)(GLsizei, GLuint*);
    GLenum(GLAPIENTRY* GetError)();
    void(GLAPIENTRY* GetIntegerv)(GLenum, GLint*);
    const GLubyte*(GLAPIENTRY* GetString)(GLenum);
    void(GLAPIENTRY* PixelStorei)(GLenum, GLint);
    void(GLAPIENTRY* ReadBuffer)(GLenum);
    void(GLAPIENTRY* ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*);
    void(GLAPIENTRY* TexImage2D)(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum,
                                 const void*);
    void(GLAPIENTRY* TexParameteri)(GLenum, GLenum, GLint);
    void(GLAPIENTRY* Viewport)(GLint, GLint, GLsizei, GLsizei);
};

// Process-wide like GLEW's own pointers, which it complements; set by each platform backend.
extern Gl11Table gl11_table;

// Loads every entry; throws EnvironmentError naming the first one the platform does not give.
void load_gl11(ProcLoader loader);

} // namespace onlab::gl

#define glBindTexture onlab::gl::gl11_table.BindTexture
#define glCullFace onlab::gl::gl11_table.CullFace
#define glDeleteTextures onlab::gl::gl11_table.DeleteTextures
#define glDisable onlab::gl::gl11_table.Disable
#define glDrawArrays onlab::gl::gl11_table.DrawArrays
#define glDrawElements onlab::gl::gl11_table.DrawElements
#define glEnable onlab::gl::gl11_table.Enable
#define glFinish onlab::gl::gl11_table.Finish
#define glFrontFace onlab::gl::gl11_table.FrontFace
#define glGenTextures onlab::gl::gl11_table.GenTextures
#define glGetError onlab::gl::gl11_table.GetError
#define glGetIntegerv onlab::gl::gl11_table.GetIntegerv
#define glGetString onlab::gl::gl11_table.GetString
#define glPixelStorei onlab::gl::gl11_table.PixelStorei
#define glReadBuffer onlab::gl::gl11_table.ReadBuffer
#define glReadPixels onlab::gl::gl11_table.ReadPixels
#define glTexImage2D onlab::gl::gl11_table.TexImage2D
#define glTexParameteri onlab::gl::gl11_table.TexParameteri
#define glViewport onlab::gl::gl11_table.Viewport

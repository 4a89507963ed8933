// The OpenGL 1.0/1.1 entry points that GLEW does not load, loaded like the rest through the
// current platform's GetProcAddress (OSMesa's, EGL's or GLX's), so that no call depends on which
// libGL the dynamic linker bound: OSMesa's context is invisible to glvnd's libGL, and a GPU's EGL
// context to OSMesa's. Included by gl/gl.h after GL/glew.h: the macros below rename the calls.
#pragma once

#include <GL/glew.h>

namespace onlab::gl11 {

using ProcLoader = void (*(*)(const char*))();

struct Table {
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
extern Table table;

// Loads every entry; throws EnvironmentError naming the first one the platform does not give.
void load(ProcLoader loader);

} // namespace onlab::gl11

#define glBindTexture onlab::gl11::table.BindTexture
#define glCullFace onlab::gl11::table.CullFace
#define glDeleteTextures onlab::gl11::table.DeleteTextures
#define glDisable onlab::gl11::table.Disable
#define glDrawArrays onlab::gl11::table.DrawArrays
#define glDrawElements onlab::gl11::table.DrawElements
#define glEnable onlab::gl11::table.Enable
#define glFinish onlab::gl11::table.Finish
#define glFrontFace onlab::gl11::table.FrontFace
#define glGenTextures onlab::gl11::table.GenTextures
#define glGetError onlab::gl11::table.GetError
#define glGetIntegerv onlab::gl11::table.GetIntegerv
#define glGetString onlab::gl11::table.GetString
#define glPixelStorei onlab::gl11::table.PixelStorei
#define glReadBuffer onlab::gl11::table.ReadBuffer
#define glReadPixels onlab::gl11::table.ReadPixels
#define glTexImage2D onlab::gl11::table.TexImage2D
#define glTexParameteri onlab::gl11::table.TexParameteri
#define glViewport onlab::gl11::table.Viewport

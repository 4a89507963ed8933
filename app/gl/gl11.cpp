// Loading the GL 1.1 entry points.
#include "gl/gl11.h"

#include <string>

#include "base/errors.h"

namespace onlab::gl {

Gl11Table gl11_table{};

void load_gl11(ProcLoader loader)
{
    Gl11Table t{};
    const auto get = [&](auto& entry, const char* name) {
        entry = reinterpret_cast<std::remove_reference_t<decltype(entry)>>(loader(name));
        if (entry == nullptr)
            throw EnvironmentError(std::string("the GL platform gives no ") + name);
    };
    get(t.BindTexture, "glBindTexture");
    get(t.CullFace, "glCullFace");
    get(t.DeleteTextures, "glDeleteTextures");
    get(t.Disable, "glDisable");
    get(t.DrawArrays, "glDrawArrays");
    get(t.DrawElements, "glDrawElements");
    get(t.Enable, "glEnable");
    get(t.Finish, "glFinish");
    get(t.FrontFace, "glFrontFace");
    get(t.GenTextures, "glGenTextures");
    get(t.GetError, "glGetError");
    get(t.GetIntegerv, "glGetIntegerv");
    get(t.GetString, "glGetString");
    get(t.PixelStorei, "glPixelStorei");
    get(t.ReadBuffer, "glReadBuffer");
    get(t.ReadPixels, "glReadPixels");
    get(t.TexImage2D, "glTexImage2D");
    get(t.TexParameteri, "glTexParameteri");
    get(t.Viewport, "glViewport");
    gl11_table = t;
}

} // namespace onlab::gl

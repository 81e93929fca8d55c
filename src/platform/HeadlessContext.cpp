// SPDX-License-Identifier: MIT
#include "platform/HeadlessContext.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include "platform/DebugOutput.h"

namespace shadelab::platform {

struct HeadlessContext::Egl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
};

namespace {

bool hasExtension(const char* list, const char* name) {
    if (list == nullptr) {
        return false;
    }
    const std::size_t length = std::strlen(name);
    for (const char* p = std::strstr(list, name); p != nullptr; p = std::strstr(p + 1, name)) {
        if ((p == list || p[-1] == ' ') && (p[length] == ' ' || p[length] == '\0')) {
            return true;
        }
    }
    return false;
}

// A hardware device, if EGL can enumerate one. Mesa's software device is skipped here, since
// the surfaceless platform gives the same llvmpipe more simply.
EGLDisplay openHardwareDevice() {
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(clientExtensions, "EGL_EXT_device_enumeration") ||
        !hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
        return EGL_NO_DISPLAY;
    }
    EGLint count = 0;
    if (!eglQueryDevicesEXT(0, nullptr, &count) || count == 0) {
        return EGL_NO_DISPLAY;
    }
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    eglQueryDevicesEXT(count, devices.data(), &count);
    for (EGLDeviceEXT device : devices) {
        const char* deviceExtensions = eglQueryDeviceStringEXT(device, EGL_EXTENSIONS);
        if (hasExtension(deviceExtensions, "EGL_MESA_device_software")) {
            continue;
        }
        // eglGetPlatformDisplayEXT, not eglGetPlatformDisplay: epoxy aborts on the latter.
        EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
        if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) {
            return display;
        }
    }
    return EGL_NO_DISPLAY;
}

EGLDisplay openSurfaceless() {
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
        return EGL_NO_DISPLAY;
    }
    EGLDisplay display =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) {
        return display;
    }
    return EGL_NO_DISPLAY;
}

// SHADELAB_GL_VERSION=3.3 caps the version asked for, so the 3.3 fallback can be exercised
// (and tested) on a driver that offers 4.5. Returns e.g. 33; 99 when unset.
int requestedMaxVersion() {
    const char* text = std::getenv("SHADELAB_GL_VERSION");
    int major = 0, minor = 0;
    if (text == nullptr || std::sscanf(text, "%d.%d", &major, &minor) != 2) {
        return 99;
    }
    return major * 10 + minor;
}

EGLContext createContext(EGLDisplay display, bool debug, int& major, int& minor) {
    const int maxVersion = requestedMaxVersion();
    const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configCount = 0;
    if (!eglChooseConfig(display, configAttributes, &config, 1, &configCount) || configCount == 0) {
        config = nullptr; // EGL_KHR_no_config_context: surfaceless rendering needs no config
    }
    // 4.5 core where the driver has it (Mesa gives 4.5, not 4.6), else the 3.3 core minimum.
    const int versions[][2] = {{4, 5}, {3, 3}};
    for (const auto& version : versions) {
        if (version[0] * 10 + version[1] > maxVersion) {
            continue; // SHADELAB_GL_VERSION asked for an older context
        }
        const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                     version[0],
                                     EGL_CONTEXT_MINOR_VERSION,
                                     version[1],
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_CONTEXT_FLAGS_KHR,
                                     debug ? EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR : 0,
                                     EGL_NONE};
        EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
        if (context != EGL_NO_CONTEXT) {
            major = version[0];
            minor = version[1];
            return context;
        }
    }
    return EGL_NO_CONTEXT;
}

} // namespace

HeadlessContext::HeadlessContext() : HeadlessContext(Options{}) {}

HeadlessContext::HeadlessContext(Options options) : egl_(std::make_unique<Egl>()) {
#ifndef NDEBUG
    options.debug = true;
#endif
    egl_->display = openHardwareDevice();
    info_.backend = "EGL device";
    if (egl_->display == EGL_NO_DISPLAY) {
        egl_->display = openSurfaceless();
        info_.backend = "EGL surfaceless (Mesa)";
    }
    if (egl_->display == EGL_NO_DISPLAY) {
        throw ContextError(
            "no headless GL is available: EGL offers neither a GPU device nor Mesa's "
            "surfaceless platform; install libegl-mesa0 and libgl1-mesa-dri");
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        throw ContextError("EGL cannot bind desktop OpenGL on " + info_.backend);
    }
    egl_->context =
        createContext(egl_->display, options.debug, info_.majorVersion, info_.minorVersion);
    if (egl_->context == EGL_NO_CONTEXT) {
        eglTerminate(egl_->display);
        if (requestedMaxVersion() < 33) {
            throw ContextError("SHADELAB_GL_VERSION asks for GL " +
                               std::string(std::getenv("SHADELAB_GL_VERSION")) +
                               ", below the 3.3 core that shadelab needs; unset it or use 3.3");
        }
        throw ContextError("the EGL driver offers no OpenGL 3.3 core context on " + info_.backend +
                           "; shadelab needs GL 3.3 or later");
    }
    makeCurrent();
    info_.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    info_.version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    if (options.debug) {
        installDebugOutput();
    }
}

HeadlessContext::~HeadlessContext() {
    eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(egl_->display, egl_->context);
    eglTerminate(egl_->display);
}

void HeadlessContext::makeCurrent() {
    if (!eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_->context)) {
        throw ContextError("eglMakeCurrent failed on " + info_.backend);
    }
}

const ContextInfo& HeadlessContext::info() const {
    return info_;
}

} // namespace shadelab::platform

//! Every other entry point of the system's headers, exported so that a program that
//! calls one still loads and runs: GL 1.0-1.3 (`GL/gl.h`, with the ARB multitexture
//! calls it declares) and 1.4-1.5 (`GL/glext.h`), GLU (`GL/glu.h`), freeglut
//! (`GL/freeglut_std.h`, `GL/freeglut_ext.h`).
//!
//! Each prints `illume: NAME is not implemented (only named); calls to it do nothing`
//! on stderr the first time it is called and, for a `gl*` call, records
//! `GL_INVALID_OPERATION`; it returns 0 (null, `GL_FALSE`) to a caller that expects an
//! integer or a pointer (the two that return a float, `glutStrokeWidthf` and
//! `glutStrokeLengthf`, give an unspecified number). The functions take no parameters in Rust: in the C calling conventions of
//! x86-64 and AArch64 the caller owns its arguments' registers and stack, so a callee
//! that reads none of them may be called with any.

/// Defines the only-named entry points and the table of their names.
macro_rules! only_named {
    ($table:ident; $($name:ident)*) => {
        $(
            #[unsafe(no_mangle)]
            #[allow(non_snake_case)]
            extern "C" fn $name() -> usize {
                crate::state::only_named(stringify!($name));
                0
            }
        )*
        /// The names of these entry points.
        pub(crate) const $table: &[&str] = &[$(stringify!($name)),*];
    };
}

only_named! { GL;
    glAccum glActiveTexture glActiveTextureARB glAlphaFunc glAreTexturesResident
    glBeginQuery glBindBuffer glBindTexture glBitmap glBlendColor glBlendEquation
    glBlendEquationSeparateATI glBlendFuncSeparate glBufferData glBufferSubData glCallList
    glCallLists glClearAccum glClearIndex glClientActiveTexture glClientActiveTextureARB
    glClipPlane glColorSubTable glColorTable glColorTableParameterfv glColorTableParameteriv
    glCompressedTexImage1D glCompressedTexImage2D glCompressedTexImage3D
    glCompressedTexSubImage1D glCompressedTexSubImage2D glCompressedTexSubImage3D
    glConvolutionFilter1D glConvolutionFilter2D glConvolutionParameterf
    glConvolutionParameterfv glConvolutionParameteri glConvolutionParameteriv
    glCopyColorSubTable glCopyColorTable glCopyConvolutionFilter1D glCopyConvolutionFilter2D
    glCopyPixels glCopyTexImage1D glCopyTexImage2D glCopyTexSubImage1D glCopyTexSubImage2D
    glCopyTexSubImage3D glDeleteBuffers glDeleteLists glDeleteQueries glDeleteTextures
    glDepthRange glDrawPixels glDrawRangeElements glEdgeFlag glEdgeFlagPointer glEdgeFlagv
    glEndList glEndQuery glEvalCoord1d glEvalCoord1dv glEvalCoord1f glEvalCoord1fv
    glEvalCoord2d glEvalCoord2dv glEvalCoord2f glEvalCoord2fv glEvalMesh1 glEvalMesh2
    glEvalPoint1 glEvalPoint2 glFeedbackBuffer glFogCoordPointer glFogCoordd glFogCoorddv
    glFogCoordf glFogCoordfv glFogf glFogfv glFogi glFogiv glGenBuffers glGenLists
    glGenQueries glGenTextures glGetBufferParameteriv glGetBufferPointerv glGetBufferSubData
    glGetClipPlane glGetColorTable glGetColorTableParameterfv glGetColorTableParameteriv
    glGetCompressedTexImage glGetConvolutionFilter glGetConvolutionParameterfv
    glGetConvolutionParameteriv glGetHistogram glGetHistogramParameterfv
    glGetHistogramParameteriv glGetLightiv glGetMapdv glGetMapfv glGetMapiv glGetMaterialiv
    glGetMinmax glGetMinmaxParameterfv glGetMinmaxParameteriv glGetPixelMapfv
    glGetPixelMapuiv glGetPixelMapusv glGetPointerv glGetPolygonStipple glGetQueryObjectiv
    glGetQueryObjectuiv glGetQueryiv glGetSeparableFilter glGetTexEnvfv glGetTexEnviv
    glGetTexGendv glGetTexGenfv glGetTexGeniv glGetTexImage glGetTexLevelParameterfv
    glGetTexLevelParameteriv glGetTexParameterfv glGetTexParameteriv glHistogram glIndexMask
    glIndexPointer glIndexd glIndexdv glIndexf glIndexfv glIndexi glIndexiv glIndexs
    glIndexsv glIndexub glIndexubv glInitNames glInterleavedArrays glIsBuffer glIsList
    glIsQuery glIsTexture glLineStipple glLineWidth glListBase glLoadName glLogicOp glMap1d
    glMap1f glMap2d glMap2f glMapBuffer glMapGrid1d glMapGrid1f glMapGrid2d glMapGrid2f
    glMinmax glMultiDrawArrays glMultiDrawElements glMultiTexCoord1d glMultiTexCoord1dARB
    glMultiTexCoord1dv glMultiTexCoord1dvARB glMultiTexCoord1f glMultiTexCoord1fARB
    glMultiTexCoord1fv glMultiTexCoord1fvARB glMultiTexCoord1i glMultiTexCoord1iARB
    glMultiTexCoord1iv glMultiTexCoord1ivARB glMultiTexCoord1s glMultiTexCoord1sARB
    glMultiTexCoord1sv glMultiTexCoord1svARB glMultiTexCoord2d glMultiTexCoord2dARB
    glMultiTexCoord2dv glMultiTexCoord2dvARB glMultiTexCoord2f glMultiTexCoord2fARB
    glMultiTexCoord2fv glMultiTexCoord2fvARB glMultiTexCoord2i glMultiTexCoord2iARB
    glMultiTexCoord2iv glMultiTexCoord2ivARB glMultiTexCoord2s glMultiTexCoord2sARB
    glMultiTexCoord2sv glMultiTexCoord2svARB glMultiTexCoord3d glMultiTexCoord3dARB
    glMultiTexCoord3dv glMultiTexCoord3dvARB glMultiTexCoord3f glMultiTexCoord3fARB
    glMultiTexCoord3fv glMultiTexCoord3fvARB glMultiTexCoord3i glMultiTexCoord3iARB
    glMultiTexCoord3iv glMultiTexCoord3ivARB glMultiTexCoord3s glMultiTexCoord3sARB
    glMultiTexCoord3sv glMultiTexCoord3svARB glMultiTexCoord4d glMultiTexCoord4dARB
    glMultiTexCoord4dv glMultiTexCoord4dvARB glMultiTexCoord4f glMultiTexCoord4fARB
    glMultiTexCoord4fv glMultiTexCoord4fvARB glMultiTexCoord4i glMultiTexCoord4iARB
    glMultiTexCoord4iv glMultiTexCoord4ivARB glMultiTexCoord4s glMultiTexCoord4sARB
    glMultiTexCoord4sv glMultiTexCoord4svARB glNewList glPassThrough glPixelMapfv
    glPixelMapuiv glPixelMapusv glPixelTransferf glPixelTransferi glPixelZoom
    glPointParameterf glPointParameterfv glPointParameteri glPointParameteriv glPointSize
    glPolygonMode glPolygonOffset glPolygonStipple glPopAttrib glPopClientAttrib glPopName
    glPrioritizeTextures glPushAttrib glPushClientAttrib glPushName glRasterPos2d
    glRasterPos2dv glRasterPos2f glRasterPos2fv glRasterPos2i glRasterPos2iv glRasterPos2s
    glRasterPos2sv glRasterPos3d glRasterPos3dv glRasterPos3f glRasterPos3fv glRasterPos3i
    glRasterPos3iv glRasterPos3s glRasterPos3sv glRasterPos4d glRasterPos4dv glRasterPos4f
    glRasterPos4fv glRasterPos4i glRasterPos4iv glRasterPos4s glRasterPos4sv glRectdv
    glRectfv glRectiv glRectsv glRenderMode glResetHistogram glResetMinmax glSampleCoverage
    glSecondaryColor3b glSecondaryColor3bv glSecondaryColor3d glSecondaryColor3dv
    glSecondaryColor3f glSecondaryColor3fv glSecondaryColor3i glSecondaryColor3iv
    glSecondaryColor3s glSecondaryColor3sv glSecondaryColor3ub glSecondaryColor3ubv
    glSecondaryColor3ui glSecondaryColor3uiv glSecondaryColor3us glSecondaryColor3usv
    glSecondaryColorPointer glSelectBuffer glSeparableFilter2D glTexCoord1d glTexCoord1dv
    glTexCoord1f glTexCoord1fv glTexCoord1i glTexCoord1iv glTexCoord1s glTexCoord1sv
    glTexCoord2d glTexCoord2dv glTexCoord2f glTexCoord2fv glTexCoord2i glTexCoord2iv
    glTexCoord2s glTexCoord2sv glTexCoord3d glTexCoord3dv glTexCoord3f glTexCoord3fv
    glTexCoord3i glTexCoord3iv glTexCoord3s glTexCoord3sv glTexCoord4d glTexCoord4dv
    glTexCoord4f glTexCoord4fv glTexCoord4i glTexCoord4iv glTexCoord4s glTexCoord4sv
    glTexCoordPointer glTexEnvf glTexEnvfv glTexEnvi glTexEnviv glTexGend glTexGendv
    glTexGenf glTexGenfv glTexGeni glTexGeniv glTexImage1D glTexImage2D glTexImage3D
    glTexParameterf glTexParameterfv glTexParameteri glTexParameteriv glTexSubImage1D
    glTexSubImage2D glTexSubImage3D glUnmapBuffer glWindowPos2d glWindowPos2dv glWindowPos2f
    glWindowPos2fv glWindowPos2i glWindowPos2iv glWindowPos2s glWindowPos2sv glWindowPos3d
    glWindowPos3dv glWindowPos3f glWindowPos3fv glWindowPos3i glWindowPos3iv glWindowPos3s
    glWindowPos3sv
}

only_named! { GLU;
    gluBeginCurve gluBeginPolygon gluBeginSurface gluBeginTrim gluBuild1DMipmapLevels
    gluBuild1DMipmaps gluBuild2DMipmapLevels gluBuild2DMipmaps gluBuild3DMipmapLevels
    gluBuild3DMipmaps gluCheckExtension gluDeleteNurbsRenderer gluDeleteTess gluEndCurve
    gluEndPolygon gluEndSurface gluEndTrim gluGetNurbsProperty gluGetString
    gluGetTessProperty gluLoadSamplingMatrices gluNewNurbsRenderer gluNewTess gluNextContour
    gluNurbsCallback gluNurbsCallbackData gluNurbsCallbackDataEXT gluNurbsCurve
    gluNurbsProperty gluNurbsSurface gluPickMatrix gluProject gluPwlCurve gluQuadricCallback
    gluScaleImage gluTessBeginContour gluTessBeginPolygon gluTessCallback gluTessEndContour
    gluTessEndPolygon gluTessNormal gluTessProperty gluTessVertex gluUnProject gluUnProject4
}

only_named! { GLUT;
    glutAddMenuEntry glutAddSubMenu glutAppStatusFunc glutAttachMenu glutBitmapCharacter
    glutBitmapHeight glutBitmapLength glutBitmapString glutBitmapWidth glutButtonBoxFunc
    glutChangeToMenuEntry glutChangeToSubMenu glutCopyColormap glutCreateMenu
    glutCreateSubWindow glutDestroyMenu glutDetachMenu glutDeviceGet glutDialsFunc
    glutEnterGameMode glutEntryFunc glutEstablishOverlay glutExit glutExtensionSupported
    glutForceJoystickFunc glutFullScreen glutFullScreenToggle glutGameModeGet
    glutGameModeString glutGetColor glutGetMenu glutGetMenuData glutGetModeValues
    glutGetProcAddress glutGetWindowData glutHideOverlay glutHideWindow glutIconifyWindow
    glutIgnoreKeyRepeat glutInitContextFlags glutInitContextFunc glutInitContextProfile
    glutInitContextVersion glutInitDisplayString glutInitErrorFunc glutInitWarningFunc
    glutJoystickFunc glutLayerGet glutLeaveFullScreen glutLeaveGameMode glutMenuDestroyFunc
    glutMenuStateFunc glutMenuStatusFunc glutMouseWheelFunc glutMultiButtonFunc
    glutMultiEntryFunc glutMultiMotionFunc glutMultiPassiveFunc glutOverlayDisplayFunc
    glutPopWindow glutPositionFunc glutPositionWindow glutPostOverlayRedisplay
    glutPostWindowOverlayRedisplay glutPushWindow glutRemoveMenuItem glutRemoveOverlay
    glutReportErrors glutReshapeWindow glutSetColor glutSetCursor glutSetIconTitle
    glutSetKeyRepeat glutSetMenu glutSetMenuData glutSetMenuFont glutSetVertexAttribCoord3
    glutSetVertexAttribNormal glutSetVertexAttribTexCoord2 glutSetWindowData
    glutSetupVideoResizing glutShowOverlay glutShowWindow glutSolidTeacup glutSolidTeaspoon
    glutSpaceballButtonFunc glutSpaceballMotionFunc glutSpaceballRotateFunc
    glutStopVideoResizing glutStrokeCharacter glutStrokeHeight glutStrokeLength
    glutStrokeLengthf glutStrokeString glutStrokeWidth glutStrokeWidthf glutTabletButtonFunc
    glutTabletMotionFunc glutUseLayer glutVideoPan glutVideoResize glutVideoResizeGet
    glutWarpPointer glutWindowStatusFunc glutWireTeacup glutWireTeaspoon
}

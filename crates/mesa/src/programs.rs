//! GL programs generic over any [`illume_gl::Gl`], shared with illume's own context.

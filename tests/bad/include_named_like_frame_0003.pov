// a scene of the user's own, named like frame 3 of include_named_like_frame

// broken.inc: breaks the render of one frame on purpose, for the render
// tests. POV-Ray stops with this message in frame 3 only (the file named
// broken_0003.pov, rendered alone or included by a master scene that names
// it choreo_frame_file), and renders the others.
#ifdef (choreo_frame_file)
  #declare Broken_File = choreo_frame_file;
#else
  #declare Broken_File = input_file_name;
#end
#if (strcmp(Broken_File, "broken_0003.pov") = 0)
  #error "frame 3 is broken on purpose"
#end

// broken.inc: breaks the render of one frame on purpose, for the render
// tests. POV-Ray stops with this message in frame 3 only (the file named
// broken_0003.pov), and renders the others.
#if (strcmp(input_file_name, "broken_0003.pov") = 0)
  #error "frame 3 is broken on purpose"
#end

// Declarations that POV-Ray never sees, for the declared-in-a-comment cases;
// only Solid is declared.
// #declare Ghost_line = sphere { 0, 1 }
/* a block comment /* with one nested */ goes on:
   #declare Ghost_block = sphere { 0, 1 } */
#declare Note = "a string \" #declare Ghost_string = sphere { 0, 1 }";
#declare Solid = /* a comment between */ sphere { 0, 1 }

// finish.inc for thrifty: the standard finish names of POV-Ray scenes, written for this project. thrifty honours
// diffuse, ambient (as POV-Ray 3.6 radiosity does) and emission; the highlight and mirror parts of these finishes
// are ignored with one warning per kind, so they are left out here.
#ifndef (Finish_Inc_Temp)
#declare Finish_Inc_Temp = version;
#declare Dull = finish { diffuse 0.6 }
#declare Shiny = finish { diffuse 0.6 }
#declare Glossy = finish { diffuse 0.6 }
#declare Phong_Dull = finish { diffuse 0.6 }
#declare Phong_Shiny = finish { diffuse 0.6 }
#declare Phong_Glossy = finish { diffuse 0.6 }
#declare Luminous = finish { ambient 1 diffuse 0 }
#declare Mirror = finish { ambient 0 diffuse 0 }
#end

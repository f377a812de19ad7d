// Parts for directives.scene: an include file's #local names stay inside it; #declare names are shared.
#local Thickness = 0.1;
#declare Shelf = box { <-1, -Thickness / 2, -0.5>, <1, Thickness / 2, 0.5> }

// A column of Count shelves, Gap apart, starting at the height Base.
#macro Shelves(Count, Gap, Base)
  #for (I, 0, Count - 1)
    object { Shelf translate (Base + I * Gap) * y }
  #end
#end

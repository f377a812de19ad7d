// Furniture for the room scenes (office, work-and-rest, library), in metres. Every piece stands on the floor
// (y = 0), centred on x = z = 0, with its front (where one sits or reads) towards -z. Place a piece by wrapping the
// call: `union { Chair(Seat, Frame) rotate <0, 30, 0> translate <1, 0, 2> }`. Pieces are built from boxes and
// cylinders that touch but do not cut through each other, so no face is half inside another object.
// Lights face one way only (emission is front-only): the panel macros build polygons with their front down or up.

// Placing: rotate <0, 90, 0> turns a piece's front from -z to -x, rotate <0, -90, 0> to +x, 180 to +z.

// Rooms -------------------------------------------------------------------------------------------------------------

// A closed room Width (x) by Depth (z) by Height, its floor at y = 0 and centred on x = z = 0: six polygons, each
// facing into the room (so light stays in and every wall is lit from inside).
#macro Room(Width, Depth, Height, FloorMat, WallMat, CeilingMat)
  #local X = Width / 2;
  #local Z = Depth / 2;
  union {
    polygon { <-X, 0, -Z>, <-X, 0, Z>, <X, 0, Z>, <X, 0, -Z> material FloorMat name "floor" }
    polygon { <-X, Height, -Z>, <X, Height, -Z>, <X, Height, Z>, <-X, Height, Z> material CeilingMat name "ceiling" }
    polygon { <-X, 0, -Z>, <-X, Height, -Z>, <-X, Height, Z>, <-X, 0, Z> material WallMat name "left wall" }
    polygon { <X, 0, -Z>, <X, 0, Z>, <X, Height, Z>, <X, Height, -Z> material WallMat name "right wall" }
    polygon { <-X, 0, -Z>, <X, 0, -Z>, <X, Height, -Z>, <-X, Height, -Z> material WallMat name "front wall" }
    polygon { <-X, 0, Z>, <-X, Height, Z>, <X, Height, Z>, <X, 0, Z> material WallMat name "back wall" }
  }
#end

// Ceiling and lamp panels ----------------------------------------------------------------------------------------

// A flat rectangular emitter SizeX by SizeZ at height 0, centred on the origin, facing down (-y): its corners run
// clockwise when seen from below. Translate it to just under the ceiling.
#macro PanelDown(SizeX, SizeZ, LightMat)
  polygon { <-SizeX / 2, 0, -SizeZ / 2>, <SizeX / 2, 0, -SizeZ / 2>, <SizeX / 2, 0, SizeZ / 2>,
            <-SizeX / 2, 0, SizeZ / 2> material LightMat }
#end

// The same rectangle facing up (+y), for lights hidden in cornices or on top of cupboards that wash the ceiling.
#macro PanelUp(SizeX, SizeZ, LightMat)
  polygon { <-SizeX / 2, 0, -SizeZ / 2>, <-SizeX / 2, 0, SizeZ / 2>, <SizeX / 2, 0, SizeZ / 2>,
            <SizeX / 2, 0, -SizeZ / 2> material LightMat }
#end

// A recessed ceiling luminaire: a shallow housing box above y = 0 (its bottom face hidden by the emitter, 2 mm
// below it) and the emitting panel facing down. Place it with its top against the ceiling at height CeilingY by
// `translate <X, CeilingY - 0.04, Z>`.
#macro CeilingLight(SizeX, SizeZ, HousingMat, LightMat)
  union {
    box { <-SizeX / 2 - 0.02, 0, -SizeZ / 2 - 0.02>, <SizeX / 2 + 0.02, 0.04, SizeZ / 2 + 0.02> material HousingMat }
    union { PanelDown(SizeX, SizeZ, LightMat) translate -0.002 * y }
  }
#end

// Tables and desks -----------------------------------------------------------------------------------------------

// A table Width (x) by Depth (z), Height tall: a 3 cm top on four 5 cm square legs set 5 cm in from the edges.
#macro Table(Width, Depth, Height, TopMat, LegMat)
  union {
    box { <-Width / 2, Height - 0.03, -Depth / 2>, <Width / 2, Height, Depth / 2> material TopMat }
    #for (I, 0, 3)
      #local Sx = (mod(I, 2) = 0) ? -1 : 1;
      #local Sz = (I < 2) ? -1 : 1;
      #local Cx = Sx * (Width / 2 - 0.075);
      #local Cz = Sz * (Depth / 2 - 0.075);
      box { <Cx - 0.025, 0, Cz - 0.025>, <Cx + 0.025, Height - 0.03, Cz + 0.025> material LegMat }
    #end
  }
#end

// A desk: a 3 cm top on two 2.5 cm side panels and a modesty panel at the back, with a drawer block on the right.
#macro Desk(Width, Depth, Height, TopMat, BodyMat)
  union {
    box { <-Width / 2, Height - 0.03, -Depth / 2>, <Width / 2, Height, Depth / 2> material TopMat }
    box { <-Width / 2, 0, -Depth / 2 + 0.02>, <-Width / 2 + 0.025, Height - 0.03, Depth / 2 - 0.02> material BodyMat }
    box { <Width / 2 - 0.025, 0, -Depth / 2 + 0.02>, <Width / 2, Height - 0.03, Depth / 2 - 0.02> material BodyMat }
    box { <-Width / 2 + 0.025, 0.25, Depth / 2 - 0.045>, <Width / 2 - 0.025, Height - 0.03, Depth / 2 - 0.02>
          material BodyMat }
    box { <Width / 2 - 0.445, 0, -Depth / 2 + 0.04>, <Width / 2 - 0.025, Height - 0.03, Depth / 2 - 0.045>
          material BodyMat }
  }
#end

// Seats -------------------------------------------------------------------------------------------------------------

// A chair, seat 45 cm high and 42 cm square on four round legs, the back rest at +z (the sitter faces -z).
#macro Chair(SeatMat, FrameMat)
  union {
    box { <-0.21, 0.42, -0.21>, <0.21, 0.45, 0.21> material SeatMat }
    #for (I, 0, 3)
      #local Cx = ((mod(I, 2) = 0) ? -1 : 1) * 0.18;
      #local Cz = ((I < 2) ? -1 : 1) * 0.18;
      cylinder { <Cx, 0, Cz>, <Cx, 0.42, Cz>, 0.015 segments 8 material FrameMat }
    #end
    cylinder { <-0.18, 0.45, 0.18>, <-0.18, 0.8, 0.18>, 0.015 segments 8 material FrameMat }
    cylinder { <0.18, 0.45, 0.18>, <0.18, 0.8, 0.18>, 0.015 segments 8 material FrameMat }
    box { <-0.21, 0.6, 0.195>, <0.21, 0.85, 0.215> material SeatMat }
  }
#end

// An office chair: a five-spoke base on a column, a padded seat and a back rest at +z.
#macro OfficeChair(SeatMat, FrameMat)
  union {
    #for (I, 0, 4)
      box { <-0.02, 0.03, 0>, <0.02, 0.06, 0.3> rotate <0, I * 72, 0> material FrameMat }
    #end
    cylinder { <0, 0.06, 0>, <0, 0.42, 0>, 0.03 segments 12 material FrameMat }
    box { <-0.24, 0.42, -0.23>, <0.24, 0.49, 0.23> material SeatMat }
    box { <-0.03, 0.49, 0.2>, <0.03, 0.6, 0.23> material FrameMat }
    box { <-0.22, 0.6, 0.2>, <0.22, 1.0, 0.27> material SeatMat }
  }
#end

// A sofa Width wide: a base, a seat cushion, a back and two arms; the sitter faces -z.
#macro Sofa(Width, CoverMat)
  union {
    box { <-Width / 2 + 0.15, 0.1, -0.4>, <Width / 2 - 0.15, 0.42, 0.25> material CoverMat }
    box { <-Width / 2, 0.1, 0.25>, <Width / 2, 0.85, 0.45> material CoverMat }
    box { <-Width / 2, 0.1, -0.45>, <-Width / 2 + 0.15, 0.62, 0.25> material CoverMat }
    box { <Width / 2 - 0.15, 0.1, -0.45>, <Width / 2, 0.62, 0.25> material CoverMat }
    box { <-Width / 2 + 0.05, 0, -0.4>, <Width / 2 - 0.05, 0.1, 0.4> material { diffuse 0.1 } }
  }
#end

// Shelves -----------------------------------------------------------------------------------------------------------

// An open shelf unit Width wide, Depth deep and Height tall, 2 cm boards: two sides, a back panel, a top, a
// bottom board 8 cm up on a plinth, and Boards - 1 boards evenly between (Boards >= 1 compartments).
#macro Shelf(Width, Depth, Height, Boards, Mat)
  union {
    box { <-Width / 2, 0, -Depth / 2>, <-Width / 2 + 0.02, Height, Depth / 2> material Mat }
    box { <Width / 2 - 0.02, 0, -Depth / 2>, <Width / 2, Height, Depth / 2> material Mat }
    box { <-Width / 2 + 0.02, 0, Depth / 2 - 0.01>, <Width / 2 - 0.02, Height, Depth / 2> material Mat }
    box { <-Width / 2 + 0.02, 0, -Depth / 2 + 0.02>, <Width / 2 - 0.02, 0.08, Depth / 2 - 0.01> material Mat }
    #local Gap = (Height - 0.1) / Boards;
    #for (I, 1, Boards)
      #local Y = 0.08 + I * Gap;
      box { <-Width / 2 + 0.02, Y - 0.02, -Depth / 2>, <Width / 2 - 0.02, Y, Depth / 2 - 0.01> material Mat }
    #end
  }
#end

// One of eight muted book-cover colours, chosen by N (any whole number).
#macro BookColour(N)
  #local K = mod(floor(abs(N)), 8);
  material { diffuse (K = 0) ? rgb <0.55, 0.12, 0.1> : (K = 1) ? rgb <0.12, 0.25, 0.45> :
                     (K = 2) ? rgb <0.18, 0.35, 0.15> : (K = 3) ? rgb <0.7, 0.62, 0.45> :
                     (K = 4) ? rgb <0.35, 0.2, 0.12> : (K = 5) ? rgb <0.6, 0.35, 0.1> :
                     (K = 6) ? rgb <0.25, 0.25, 0.3> : rgb <0.65, 0.6, 0.55> }
#end

// A row of books standing on y = 0 from x = -Length / 2 to Length / 2, spines at z = -Depth / 2 facing -z. Book
// widths, heights and colours vary with a hash of Seed and the book's number; the row ends before Length.
#macro BookRow(Length, Depth, MaxHeight, Seed)
  union {
    #local X = -Length / 2 + 0.005;
    #local N = 0;
    #while (X < Length / 2 - 0.06)
      #local H = mod(N * 7919 + Seed * 104729, 97) / 97;
      #local W = 0.02 + 0.025 * mod(N * 31 + Seed * 17, 5) / 4;
      #local Tall = MaxHeight * (0.7 + 0.3 * H);
      box { <X, 0, -Depth / 2>, <X + W - 0.002, Tall, Depth / 2> BookColour(N * 5 + Seed * 3 + H * 11) }
      #local X = X + W;
      #local N = N + 1;
    #end
  }
#end

// A Shelf filled with books: each compartment holds a BookRow (the boards as in Shelf).
#macro Bookcase(Width, Depth, Height, Boards, Mat, Seed)
  union {
    Shelf(Width, Depth, Height, Boards, Mat)
    #local Gap = (Height - 0.1) / Boards;
    #for (I, 0, Boards - 1)
      #local Y = (I = 0) ? 0.08 : 0.08 + I * Gap;
      union { BookRow(Width - 0.04, Depth - 0.06, Gap - 0.06, Seed * 13 + I) translate <0, Y, -0.015> }
    #end
  }
#end

// Office things ---------------------------------------------------------------------------------------------------

// A flat monitor on a stand, screen 55 x 33 cm facing -z, its foot on y = 0 (put it on a desk top). The screen is
// dark unless ScreenMat emits.
#macro Monitor(CaseMat, ScreenMat)
  union {
    box { <-0.12, 0, -0.1>, <0.12, 0.015, 0.1> material CaseMat }
    box { <-0.03, 0.015, 0.02>, <0.03, 0.12, 0.05> material CaseMat }
    box { <-0.28, 0.1, -0.02>, <0.28, 0.45, 0.02> material CaseMat }
    polygon { <-0.265, 0.115, -0.021>, <-0.265, 0.435, -0.021>, <0.265, 0.435, -0.021>, <0.265, 0.115, -0.021>
              material ScreenMat }
  }
#end

// A floor uplighter Height tall: a weighted base, a pole, and an open bowl whose emitting disc faces up, inside
// and below the rim, so it lights the ceiling and cannot be seen from eye height.
#macro Uplighter(Height, BodyMat, LightMat)
  union {
    cylinder { <0, 0, 0>, <0, 0.03, 0>, 0.15 segments 24 material BodyMat }
    cylinder { <0, 0.03, 0>, <0, Height - 0.12, 0>, 0.012 segments 8 material BodyMat }
    cone { <0, Height - 0.12, 0>, 0.05, <0, Height, 0>, 0.22 segments 24 open double_sided material BodyMat }
    disc { <0, Height - 0.04, 0>, y, 0.16 segments 24 material LightMat }
  }
#end

// A desk lamp: a round foot, an upright arm and a shade pointing down, its emitting disc facing down 30 cm over
// the foot, 40 cm forward of the arm (towards -z).
#macro DeskLamp(BodyMat, LightMat)
  union {
    cylinder { <0, 0, 0>, <0, 0.02, 0>, 0.08 segments 16 material BodyMat }
    cylinder { <0, 0.02, 0.0>, <0, 0.42, 0>, 0.01 segments 8 material BodyMat }
    cylinder { <0, 0.42, 0.0>, <0, 0.42, -0.36>, 0.01 segments 8 material BodyMat }
    cone { <0, 0.43, -0.4>, 0.03, <0, 0.33, -0.4>, 0.09 segments 16 open double_sided material BodyMat }
    disc { <0, 0.35, -0.4>, -y, 0.075 segments 16 material LightMat }
  }
#end

// The office room of office.scene and walkthrough.scene: walls, furniture and the two ceiling panels, without a
// camera or settings. Units: metres; the room is 4.4 m wide (x), 4 m deep (z) and 2.7 m high, the floor at y = 0.
#include "furniture.inc"

#declare RoomHeight = 2.7;
#declare White = material { diffuse rgb <0.78, 0.77, 0.74> }
#declare Ceiling = material { diffuse 0.8 }
#declare FloorMat = material { diffuse rgb <0.42, 0.4, 0.37> }
#declare DeskRed = material { diffuse rgb <0.8, 0.16, 0.06> }     // the desk that bleeds onto the wall
#declare Carpet = material { diffuse rgb <0.1, 0.3, 0.55> }
#declare Wood = material { diffuse rgb <0.55, 0.4, 0.25> }
#declare Metal = material { diffuse rgb <0.35, 0.35, 0.37> }
#declare Dark = material { diffuse 0.06 }
#declare Fabric = material { diffuse rgb <0.2, 0.2, 0.25> }
#declare Paper = material { diffuse 0.82 }
#declare Panel = material { diffuse 0 emission rgb <11, 10.8, 10.2> }   // 0.6 m by 1.2 m each

union { Room(4.4, 4, RoomHeight, FloorMat, White, Ceiling) }

// The desk against the back wall (z = 2), the chair pulled up to it, facing the wall.
#declare DeskX = 0.55;
#declare DeskZ = 2 - 0.41;
#declare DeskTop = 0.74;
union { Desk(1.6, 0.8, DeskTop, DeskRed, DeskRed) translate <DeskX, 0, DeskZ> name "desk" }
union { Monitor(Dark, Dark) translate <DeskX - 0.1, DeskTop, DeskZ + 0.15> name "monitor" }
box { <-0.22, 0, -0.08>, <0.22, 0.02, 0.08> translate <DeskX - 0.1, DeskTop, DeskZ - 0.15> material Metal
      name "keyboard" }
box { <-0.105, 0, -0.15>, <0.105, 0.004, 0.15> rotate <0, -15, 0> translate <DeskX + 0.5, DeskTop, DeskZ - 0.1>
      material Paper name "papers" }
union { BookRow(0.3, 0.22, 0.26, 4) translate <DeskX - 0.55, DeskTop, DeskZ + 0.22> name "desk books" }
union { OfficeChair(Fabric, Metal) rotate <0, 180, 0> translate <DeskX - 0.1, 0, DeskZ - 0.7> name "chair" }

// Two bookcases against the left wall (x = -2.2), their fronts facing into the room (+x).
#for (I, 0, 1)
  union { Bookcase(0.9, 0.35, 2.0, 5, Wood, I + 1) rotate <0, -90, 0> translate <-2.2 + 0.176, 0, 0.45 + I * 0.91>
          name "bookcase" }
#end

// A filing cabinet against the right wall, with a box file on top.
box { <2.2 - 0.6, 0, 0.1>, <2.2 - 0.001, 0.72, 0.6> material Metal name "cabinet" }
box { <2.2 - 0.5, 0.72, 0.2>, <2.2 - 0.15, 0.98, 0.28> material { diffuse rgb <0.2, 0.45, 0.2> } name "box file" }

// A carpet in the free part of the floor, 1 cm thick.
box { <-1.5, 0, -1.5>, <0.6, 0.01, 0.5> material Carpet name "carpet" }

// Two recessed ceiling panels, one over the desk and one over the middle of the room, facing down.
union { CeilingLight(0.6, 1.2, White, Panel) translate <DeskX, RoomHeight - 0.04, 1.1> name "panel over desk" }
union { CeilingLight(0.6, 1.2, White, Panel) translate <-0.9, RoomHeight - 0.04, -0.3> name "panel in the middle" }

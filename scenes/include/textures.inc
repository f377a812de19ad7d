// textures.inc for thrifty, written for this project: the pigment, texture and material names of POV-Ray's
// textures.inc that scenes use. Patterns (marble, agate, wood, clouds) are not drawn yet, so each pigment is one
// plain colour near the pattern's overall tone; metals reflect their colour diffusely, glass is a faint opaque
// tint (thrifty draws no transparency), skies and starfields are their main colour.
#ifndef (Textures_Inc_Temp)
#declare Textures_Inc_Temp = version;
#include "finish.inc"

// Stones and minerals (pigments)
#declare Jade = pigment { color rgb <0.25, 0.55, 0.30> }
#declare Red_Marble = pigment { color rgb <0.80, 0.45, 0.40> }
#declare White_Marble = pigment { color rgb <0.85, 0.85, 0.82> }
#declare Blood_Marble = pigment { color rgb <0.55, 0.10, 0.10> }
#declare Blue_Agate = pigment { color rgb <0.45, 0.45, 0.70> }
#declare Sapphire_Agate = pigment { color rgb <0.20, 0.25, 0.60> }
#declare Brown_Agate = pigment { color rgb <0.55, 0.35, 0.20> }
#declare Pink_Granite = pigment { color rgb <0.80, 0.60, 0.55> }
#declare PinkAlabaster = texture { pigment { color rgb <0.90, 0.78, 0.72> } finish { diffuse 0.7 } }

// Skies and clouds (pigments)
#declare Blue_Sky = pigment { color rgb <0.45, 0.60, 0.90> }
#declare Bright_Blue_Sky = pigment { color rgb <0.55, 0.70, 1.00> }
#declare Blue_Sky2 = pigment { color rgb <0.50, 0.62, 0.90> }
#declare Blue_Sky3 = pigment { color rgb <0.40, 0.55, 0.85> }
#declare Blood_Sky = pigment { color rgb <0.70, 0.25, 0.15> }
#declare Apocalypse = pigment { color rgb <0.55, 0.25, 0.15> }
#declare Clouds = pigment { color rgb <0.75, 0.78, 0.85> }
#declare FBM_Clouds = pigment { color rgb <0.65, 0.70, 0.85> }
#declare Shadow_Clouds = texture { pigment { color rgb <0.55, 0.60, 0.70> } finish { diffuse 0.7 } }

// Woods (pigments, then textures)
#declare Cherry_Wood = pigment { color rgb <0.55, 0.30, 0.20> }
#declare Pine_Wood = pigment { color rgb <0.80, 0.65, 0.40> }
#declare Dark_Wood = pigment { color rgb <0.40, 0.25, 0.12> }
#declare Tan_Wood = pigment { color rgb <0.75, 0.55, 0.35> }
#declare White_Wood = pigment { color rgb <0.85, 0.78, 0.65> }
#declare Tom_Wood = pigment { color rgb <0.70, 0.45, 0.25> }
#declare DMFWood1 = pigment { color rgb <0.60, 0.40, 0.22> }
#declare DMFWood2 = pigment { color rgb <0.55, 0.35, 0.20> }
#declare DMFWood3 = pigment { color rgb <0.70, 0.50, 0.30> }
#declare DMFWood4 = pigment { color rgb <0.65, 0.45, 0.25> }
#declare DMFWood5 = pigment { color rgb <0.50, 0.32, 0.18> }
#declare DMFLightOak = pigment { color rgb <0.80, 0.62, 0.40> }
#declare DMFDarkOak = pigment { color rgb <0.45, 0.28, 0.15> }
#declare DMFWood6 = texture { pigment { color rgb <0.58, 0.38, 0.22> } finish { diffuse 0.7 } }
#declare EMBWood1 = texture { pigment { color rgb <0.62, 0.42, 0.25> } finish { diffuse 0.7 } }
#declare Yellow_Pine = texture { pigment { color rgb <0.85, 0.68, 0.40> } finish { diffuse 0.7 } }
#declare Rosewood = texture { pigment { color rgb <0.45, 0.20, 0.12> } finish { diffuse 0.7 } }
#declare Sandalwood = texture { pigment { color rgb <0.80, 0.62, 0.45> } finish { diffuse 0.7 } }
#declare Cork = texture { pigment { color rgb <0.70, 0.52, 0.35> } finish { diffuse 0.7 } }

// Glass: thrifty draws opaque surfaces, so glass is a faint tint that reflects little
#declare Glass_Finish = finish { diffuse 0.1 }
#declare Glass = texture { pigment { color rgb <0.9, 0.9, 0.9> } finish { Glass_Finish } }
#declare Glass2 = texture { pigment { color rgb <0.9, 0.9, 0.9> } finish { Glass_Finish } }
#declare Glass3 = texture { pigment { color rgb <0.85, 0.9, 0.9> } finish { Glass_Finish } }
#declare Green_Glass = texture { pigment { color rgb <0.6, 0.9, 0.6> } finish { Glass_Finish } }
#declare NBglass = texture { pigment { color rgb <0.85, 0.9, 0.85> } finish { Glass_Finish } }
#declare NBoldglass = texture { pigment { color rgb <0.8, 0.85, 0.8> } finish { Glass_Finish } }
#declare NBwinebottle = texture { pigment { color rgb <0.3, 0.5, 0.3> } finish { Glass_Finish } }
#declare NBbeerbottle = texture { pigment { color rgb <0.6, 0.4, 0.2> } finish { Glass_Finish } }
#declare Ruby_Glass = texture { pigment { color rgb <0.8, 0.2, 0.3> } finish { Glass_Finish } }
#declare Dark_Green_Glass = texture { pigment { color rgb <0.2, 0.5, 0.3> } finish { Glass_Finish } }
#declare Yellow_Glass = texture { pigment { color rgb <0.9, 0.85, 0.4> } finish { Glass_Finish } }
#declare Orange_Glass = texture { pigment { color rgb <0.95, 0.6, 0.3> } finish { Glass_Finish } }
#declare Vicks_Bottle_Glass = texture { pigment { color rgb <0.3, 0.4, 0.8> } finish { Glass_Finish } }
#declare M_Glass = material { texture { Glass } }
#declare M_Glass2 = material { texture { Glass2 } }
#declare M_Glass3 = material { texture { Glass3 } }
#declare M_Green_Glass = material { texture { Green_Glass } }
#declare M_NB_Glass = material { texture { NBglass } }
#declare M_NB_Old_Glass = material { texture { NBoldglass } }
#declare M_NB_Winebottle_Glass = material { texture { NBwinebottle } }
#declare M_NB_Beerbottle_Glass = material { texture { NBbeerbottle } }
#declare M_Ruby_Glass = material { texture { Ruby_Glass } }
#declare M_Dark_Green_Glass = material { texture { Dark_Green_Glass } }
#declare M_Yellow_Glass = material { texture { Yellow_Glass } }
#declare M_Orange_Glass = material { texture { Orange_Glass } }
#declare M_Vicks_Bottle_Glass = material { texture { Vicks_Bottle_Glass } }

// Metals: their colour reflected diffusely (the mirror is not shown)
#declare Metal = finish { diffuse 0.7 }
#declare SilverFinish = finish { diffuse 0.7 }
#declare Metallic_Finish = finish { diffuse 0.7 }
#declare Chrome_Texture = texture { pigment { color rgb <0.65, 0.65, 0.68> } finish { Metal } }
#declare Brass_Texture = texture { pigment { color rgb <0.70, 0.55, 0.25> } finish { Metal } }
#declare Gold_Texture = texture { pigment { color rgb <0.85, 0.65, 0.25> } finish { Metal } }
#declare Bronze_Texture = texture { pigment { color rgb <0.60, 0.40, 0.20> } finish { Metal } }
#declare Copper_Texture = texture { pigment { color rgb <0.70, 0.40, 0.25> } finish { Metal } }
#declare Silver_Texture = texture { pigment { color rgb <0.80, 0.80, 0.82> } finish { Metal } }
#declare Chrome_Metal = texture { Chrome_Texture }
#declare Brass_Metal = texture { Brass_Texture }
#declare Bronze_Metal = texture { Bronze_Texture }
#declare Gold_Metal = texture { Gold_Texture }
#declare Silver_Metal = texture { Silver_Texture }
#declare Copper_Metal = texture { Copper_Texture }
#declare Polished_Chrome = texture { pigment { color rgb <0.75, 0.75, 0.78> } finish { Metal } }
#declare Polished_Brass = texture { pigment { color rgb <0.75, 0.60, 0.28> } finish { Metal } }
#declare New_Brass = texture { pigment { color rgb <0.78, 0.62, 0.30> } finish { Metal } }
#declare Spun_Brass = texture { pigment { color rgb <0.70, 0.56, 0.28> } finish { Metal } }
#declare Brushed_Aluminum = texture { pigment { color rgb <0.70, 0.72, 0.75> } finish { Metal } }
#declare Silver1_Colour = color rgb <0.80, 0.80, 0.82>;
#declare Silver2_Colour = color rgb <0.75, 0.75, 0.78>;
#declare Silver3_Colour = color rgb <0.70, 0.70, 0.72>;
#declare Silver1 = texture { pigment { Silver1_Colour } finish { SilverFinish } }
#declare Silver2 = texture { pigment { Silver2_Colour } finish { SilverFinish } }
#declare Silver3 = texture { pigment { Silver3_Colour } finish { SilverFinish } }
#declare Brass_Valley = texture { pigment { color rgb <0.60, 0.45, 0.20> } finish { Metal } }
#declare Rust = texture { pigment { color rgb <0.55, 0.28, 0.12> } finish { diffuse 0.7 } }
#declare Rusty_Iron = texture { pigment { color rgb <0.45, 0.28, 0.18> } finish { diffuse 0.7 } }
#declare Soft_Silver = texture { pigment { color rgb <0.85, 0.85, 0.85> } finish { Metal } }
#declare New_Penny = texture { pigment { color rgb <0.80, 0.45, 0.28> } finish { Metal } }
#declare Tinny_Brass = texture { pigment { color rgb <0.72, 0.60, 0.35> } finish { Metal } }
#declare Gold_Nugget = texture { pigment { color rgb <0.85, 0.70, 0.30> } finish { Metal } }
#declare Aluminum = texture { pigment { color rgb <0.75, 0.76, 0.78> } finish { Metal } }
#declare Bright_Bronze = texture { pigment { color rgb <0.75, 0.50, 0.25> } finish { Metal } }

// Others
#declare Candy_Cane = pigment { color rgb <0.95, 0.60, 0.60> }
#declare Peel = pigment { color rgb <0.95, 0.55, 0.15> }
#declare Y_Gradient = pigment { color rgb <0.5, 0.5, 0.5> }
#declare X_Gradient = pigment { color rgb <0.5, 0.5, 0.5> }
#declare Water = texture { pigment { color rgb <0.35, 0.45, 0.55> } finish { diffuse 0.3 } }
#declare M_Water = material { texture { Water } }
#declare Lightning1 = texture { pigment { color rgb <0.25, 0.25, 0.45> } finish { diffuse 0.7 } }
#declare Lightning2 = texture { pigment { color rgb <0.25, 0.25, 0.45> } finish { diffuse 0.7 } }
#declare Starfield = texture { pigment { color rgb <0.02, 0.02, 0.02> } finish { diffuse 0.7 } }
// The marble colour maps, for pigments of one's own (shown as their mean colour).
#declare White_Marble_Map = color_map { [0.0 rgb <0.9, 0.9, 0.88>] [0.8 rgb <0.85, 0.85, 0.82>] [1.0 rgb <0.5, 0.5, 0.5>] }
#declare Red_Marble_Map = color_map { [0.0 rgb <0.85, 0.5, 0.45>] [0.8 rgb <0.8, 0.45, 0.4>] [1.0 rgb <0.5, 0.15, 0.1>] }
#declare Blood_Marble_Map = color_map { [0.0 rgb <0.6, 0.12, 0.12>] [0.8 rgb <0.5, 0.08, 0.08>] [1.0 rgb <0.2, 0.0, 0.0>] }
#end

// functions.inc for thrifty: the names of POV-Ray's internal functions (f_sphere, f_noise3d, ...), written for
// this project. Each is `function { internal("name") }`: thrifty evaluates f_r, f_sphere, f_torus, f_ellipsoid
// and f_rounded_box when a scene calls them; the others (patterns, noises, algebraic surfaces) are accepted, so a
// scene that names them in an isosurface or a function pattern loads, and calling one reports it.
#ifndef (Functions_Inc_Temp)
#declare Functions_Inc_Temp = version;
#declare f_agate = function { internal("f_agate") }
#declare f_algbr_cyl1 = function { internal("f_algbr_cyl1") }
#declare f_algbr_cyl2 = function { internal("f_algbr_cyl2") }
#declare f_algbr_cyl3 = function { internal("f_algbr_cyl3") }
#declare f_algbr_cyl4 = function { internal("f_algbr_cyl4") }
#declare f_bicorn = function { internal("f_bicorn") }
#declare f_bifolia = function { internal("f_bifolia") }
#declare f_blob = function { internal("f_blob") }
#declare f_blob2 = function { internal("f_blob2") }
#declare f_boxed = function { internal("f_boxed") }
#declare f_boy_surface = function { internal("f_boy_surface") }
#declare f_bozo = function { internal("f_bozo") }
#declare f_brick = function { internal("f_brick") }
#declare f_bumps = function { internal("f_bumps") }
#declare f_checker = function { internal("f_checker") }
#declare f_comma = function { internal("f_comma") }
#declare f_crackle = function { internal("f_crackle") }
#declare f_cross_ellipsoids = function { internal("f_cross_ellipsoids") }
#declare f_crossed_trough = function { internal("f_crossed_trough") }
#declare f_cubic_saddle = function { internal("f_cubic_saddle") }
#declare f_cushion = function { internal("f_cushion") }
#declare f_cylindrical = function { internal("f_cylindrical") }
#declare f_dents = function { internal("f_dents") }
#declare f_devils_curve = function { internal("f_devils_curve") }
#declare f_devils_curve_2d = function { internal("f_devils_curve_2d") }
#declare f_dupin_cyclid = function { internal("f_dupin_cyclid") }
#declare f_ellipsoid = function { internal("f_ellipsoid") }
#declare f_enneper = function { internal("f_enneper") }
#declare f_flange_cover = function { internal("f_flange_cover") }
#declare f_folium_surface = function { internal("f_folium_surface") }
#declare f_folium_surface_2d = function { internal("f_folium_surface_2d") }
#declare f_glob = function { internal("f_glob") }
#declare f_gradientX = function { internal("f_gradientX") }
#declare f_gradientY = function { internal("f_gradientY") }
#declare f_gradientZ = function { internal("f_gradientZ") }
#declare f_granite = function { internal("f_granite") }
#declare f_heart = function { internal("f_heart") }
#declare f_helical_torus = function { internal("f_helical_torus") }
#declare f_helix1 = function { internal("f_helix1") }
#declare f_helix2 = function { internal("f_helix2") }
#declare f_hetero_mf = function { internal("f_hetero_mf") }
#declare f_hex_x = function { internal("f_hex_x") }
#declare f_hex_y = function { internal("f_hex_y") }
#declare f_hexagon = function { internal("f_hexagon") }
#declare f_hunt_surface = function { internal("f_hunt_surface") }
#declare f_hyperbolic_torus = function { internal("f_hyperbolic_torus") }
#declare f_isect_ellipsoids = function { internal("f_isect_ellipsoids") }
#declare f_kampyle_of_eudoxus = function { internal("f_kampyle_of_eudoxus") }
#declare f_kampyle_of_eudoxus_2d = function { internal("f_kampyle_of_eudoxus_2d") }
#declare f_klein_bottle = function { internal("f_klein_bottle") }
#declare f_kummer_surface_v1 = function { internal("f_kummer_surface_v1") }
#declare f_kummer_surface_v2 = function { internal("f_kummer_surface_v2") }
#declare f_lemniscate_of_gerono = function { internal("f_lemniscate_of_gerono") }
#declare f_lemniscate_of_gerono_2d = function { internal("f_lemniscate_of_gerono_2d") }
#declare f_leopard = function { internal("f_leopard") }
#declare f_mandel = function { internal("f_mandel") }
#declare f_marble = function { internal("f_marble") }
#declare f_mesh1 = function { internal("f_mesh1") }
#declare f_mitre = function { internal("f_mitre") }
#declare f_nodal_cubic = function { internal("f_nodal_cubic") }
#declare f_noise3d = function { internal("f_noise3d") }
#declare f_noise_generator = function { internal("f_noise_generator") }
#declare f_odd = function { internal("f_odd") }
#declare f_onion = function { internal("f_onion") }
#declare f_ovals_of_cassini = function { internal("f_ovals_of_cassini") }
#declare f_parabolic_torus = function { internal("f_parabolic_torus") }
#declare f_paraboloid = function { internal("f_paraboloid") }
#declare f_ph = function { internal("f_ph") }
#declare f_pillow = function { internal("f_pillow") }
#declare f_piriform = function { internal("f_piriform") }
#declare f_piriform_2d = function { internal("f_piriform_2d") }
#declare f_poly4 = function { internal("f_poly4") }
#declare f_polytubes = function { internal("f_polytubes") }
#declare f_quantum = function { internal("f_quantum") }
#declare f_quartic_cylinder = function { internal("f_quartic_cylinder") }
#declare f_quartic_paraboloid = function { internal("f_quartic_paraboloid") }
#declare f_quartic_saddle = function { internal("f_quartic_saddle") }
#declare f_r = function { internal("f_r") }
#declare f_ridge = function { internal("f_ridge") }
#declare f_ridged_mf = function { internal("f_ridged_mf") }
#declare f_ripples = function { internal("f_ripples") }
#declare f_rounded_box = function { internal("f_rounded_box") }
#declare f_snoise3d = function { internal("f_snoise3d") }
#declare f_sphere = function { internal("f_sphere") }
#declare f_spherical = function { internal("f_spherical") }
#declare f_spikes = function { internal("f_spikes") }
#declare f_spikes_2d = function { internal("f_spikes_2d") }
#declare f_spiral = function { internal("f_spiral") }
#declare f_spiral1 = function { internal("f_spiral1") }
#declare f_spiral2 = function { internal("f_spiral2") }
#declare f_spotted = function { internal("f_spotted") }
#declare f_steiners_roman = function { internal("f_steiners_roman") }
#declare f_strophoid = function { internal("f_strophoid") }
#declare f_strophoid_2d = function { internal("f_strophoid_2d") }
#declare f_superellipsoid = function { internal("f_superellipsoid") }
#declare f_th = function { internal("f_th") }
#declare f_torus = function { internal("f_torus") }
#declare f_torus2 = function { internal("f_torus2") }
#declare f_torus_gumdrop = function { internal("f_torus_gumdrop") }
#declare f_umbrella = function { internal("f_umbrella") }
#declare f_waves = function { internal("f_waves") }
#declare f_witch_of_agnesi = function { internal("f_witch_of_agnesi") }
#declare f_witch_of_agnesi_2d = function { internal("f_witch_of_agnesi_2d") }
#declare f_wood = function { internal("f_wood") }
#declare f_wrinkles = function { internal("f_wrinkles") }

// eval_pigment(Pigment, Point): the pigment's colour at a point; thrifty's pigments are one colour each.
#macro eval_pigment(Pigment, Point)
  #local Result = pigment { Pigment };
  Result
#end
#end

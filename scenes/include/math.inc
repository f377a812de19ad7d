// math.inc for thrifty, written for this project: a few of the numeric macros POV-Ray's math.inc names, so that
// scenes which include it load. The vector-field functions (fn_Gradient and friends) are not here yet.
#ifndef (Math_Inc_Temp)
#declare Math_Inc_Temp = version;

#macro even(N) (mod(N, 2) = 0) #end
#macro odd(N) (mod(N, 2) != 0) #end
#macro sgn(X) select(X, -1, 0, 1) #end
#macro clip(V, Min, Max) min(Max, max(Min, V)) #end
#macro clamp(V, Min, Max) (mod(V - Min, Max - Min) + Min) #end
#macro max3(A, B, C) max(A, B, C) #end
#macro min3(A, B, C) min(A, B, C) #end
#macro adj_range(V, Min, Max) (V * (Max - Min) + Min) #end
#macro adj_range2(V, InMin, InMax, OutMin, OutMax)
  ((V - InMin) / (InMax - InMin) * (OutMax - OutMin) + OutMin)
#end
#macro Interpolate(T, T0, T1, From, To, Power)
  ((From) + ((To) - (From)) * pow(((T) - (T0)) / ((T1) - (T0)), Power))
#end
#macro Mean(A) #local N = dimension_size(A, 1); #local S = 0; #for (I, 0, N - 1) #local S = S + A[I]; #end (S / N) #end
#macro VDist(A, B) vlength((A) - (B)) #end
#macro VAngle(A, B) acos(min(1, vdot(vnormalize(A), vnormalize(B)))) #end
#macro VAngleD(A, B) degrees(acos(min(1, vdot(vnormalize(A), vnormalize(B))))) #end
#macro VZero(V) (vlength(V) = 0) #end
#macro VZeroTol(V, Tol) (vlength(V) < (Tol)) #end
#macro VMin(V) min(V.x, V.y, V.z) #end
#macro VMax(V) max(V.x, V.y, V.z) #end
#macro VWith_Len(V, Len) (vnormalize(V) * (Len)) #end
#macro VProject_Axis(V, Axis) (vnormalize(Axis) * vdot(V, vnormalize(Axis))) #end
#macro VProject_Plane(V, Normal) ((V) - vnormalize(Normal) * vdot(V, vnormalize(Normal))) #end
#declare f_sqr = function(X) { X * X }
#end

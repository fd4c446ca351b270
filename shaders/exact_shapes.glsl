// Ray intersections with the models' true shapes in float, in the meshes' own coordinates: the
// GPU twin of engine/reference/exact_shapes.cpp, with the same conventions (first hit at t >= 0,
// outward unit normal; a cube seen from inside shows nothing, a sphere, cylinder or cone its far
// side, a torus the point where the ray starts inside it).
//
// Float needs two things double did not. Every shape is solved from the ray's point nearest the
// shape's centre (the caller's origin), so the coefficients are of the shape's size and not of the
// camera distance (at 30 units, b^2 - 4ac of the cylinder cancelled to 1e-5 of its terms). And
// the torus, marched by its distance as in double, stops at 1e-5 and is then polished by Newton's
// method on that distance, which float cannot march to directly.
#ifndef TP3_EXACT_SHAPES_GLSL
#define TP3_EXACT_SHAPES_GLSL

// The nearest candidate so far: t < 0 is none. A zero normal (the cone's apex) has no direction.
struct ExactHit {
    float t;
    vec3 normal;
};

void keepNearest(inout ExactHit best, float t, vec3 n, float tMin) {
    if (n == vec3(0.0)) return;
    if (t >= tMin && (best.t < tMin || t < best.t)) best = ExactHit(t, normalize(n));
}

// Real roots of a t^2 + b t + c = 0, smaller first, in the form that avoids cancellation.
int solveQuadratic(float a, float b, float c, out float t0, out float t1) {
    t0 = t1 = 0.0;
    if (abs(a) < 1e-30) {  // the ray is parallel to a generating line
        if (abs(b) < 1e-30) return 0;
        t0 = t1 = -c / b;
        return 1;
    }
    float disc = b * b - 4.0 * a * c;
    if (disc < 0.0) return 0;
    float q = -0.5 * (b + (b < 0.0 ? -sqrt(disc) : sqrt(disc)));
    t0 = q / a;
    t1 = q != 0.0 ? c / q : t0;
    if (t0 > t1) {
        float s = t0;
        t0 = t1;
        t1 = s;
    }
    return 2;
}

// In every function: o the origin (near the shape), d the unit direction, hits at t >= tMin
// (tMin <= 0: the near plane lies behind o by -tMin).

ExactHit intersectCube(vec3 o, vec3 d, float tMin, float halfSide) {
    ExactHit none = ExactHit(-1e30, vec3(0.0));
    float tNear = -1e30, tFar = 1e30;
    int axis = -1;
    for (int k = 0; k < 3; ++k) {
        if (d[k] == 0.0) {
            if (abs(o[k]) > halfSide) return none;
            continue;
        }
        float t0 = (-halfSide - o[k]) / d[k], t1 = (halfSide - o[k]) / d[k];
        if (t0 > t1) {
            float s = t0;
            t0 = t1;
            t1 = s;
        }
        if (t0 > tNear) {
            tNear = t0;
            axis = k;
        }
        tFar = min(tFar, t1);
    }
    if (axis < 0 || tNear > tFar || tNear < tMin) return none;  // a miss, or from inside
    vec3 n = vec3(0.0);
    n[axis] = d[axis] > 0.0 ? -1.0 : 1.0;
    return ExactHit(tNear, n);
}

ExactHit intersectSphere(vec3 o, vec3 d, float tMin, float radius) {
    ExactHit best = ExactHit(-1e30, vec3(0.0));
    // o is the ray's point nearest the centre: the half chord is sqrt(r^2 - |o|^2), with no
    // cancellation between b^2 and 4ac.
    float b = dot(o, d);
    vec3 f = o - b * d;
    float disc = radius * radius - dot(f, f);
    if (disc < 0.0) return best;
    float h = sqrt(disc);
    for (int i = 0; i < 2; ++i) {
        float t = -b + (i == 0 ? -h : h);
        keepNearest(best, t, o + t * d, tMin);
    }
    return best;
}

// GLU's cylinder: radius r0 + (r1 - r0) z / h for z in [0, h], flat caps where the radius is
// not 0.
ExactHit intersectFrustum(vec3 o, vec3 d, float tMin, float r0, float r1, float h) {
    ExactHit best = ExactHit(-1e30, vec3(0.0));
    float k = (r1 - r0) / h;
    float ro = r0 + k * o.z;
    float a = d.x * d.x + d.y * d.y - k * k * d.z * d.z;
    float b = 2.0 * (o.x * d.x + o.y * d.y - k * ro * d.z);
    float c = o.x * o.x + o.y * o.y - ro * ro;
    float t0, t1;
    int n = solveQuadratic(a, b, c, t0, t1);
    for (int i = 0; i < n; ++i) {
        float t = i == 0 ? t0 : t1;
        vec3 p = o + t * d;
        if (p.z < 0.0 || p.z > h) continue;  // the cone's other nappe, beyond the caps
        keepNearest(best, t, vec3(p.x, p.y, -k * (r0 + k * p.z)), tMin);
    }
    for (int cap = 0; cap < 2; ++cap) {
        float z = cap == 0 ? 0.0 : h, radius = cap == 0 ? r0 : r1;
        if (radius <= 0.0 || d.z == 0.0) continue;
        float t = (z - o.z) / d.z;
        vec3 p = o + t * d;
        if (p.x * p.x + p.y * p.y <= radius * radius) keepNearest(best, t, vec3(0.0, 0.0, cap == 0 ? -1.0 : 1.0), tMin);
    }
    return best;
}

// Euclidean distance to the torus about z (ring R, tube r): marching by it cannot step over the
// surface, so the first hit is found, which a float quartic solver does not promise near
// tangency.
float torusDistance(vec3 p, float R, float r) { return length(vec2(length(p.xy) - R, p.z)) - r; }

vec3 torusNormal(vec3 p, float R) {
    vec2 ring = R * normalize(p.xy);  // the tube's centre nearest p
    return normalize(p - vec3(ring, 0.0));
}

ExactHit intersectTorus(vec3 o, vec3 d, float tMin, float r, float R) {
    ExactHit none = ExactHit(-1e30, vec3(0.0));
    float outer = R + r;
    float half2 = outer * outer - dot(o, o);  // o is nearest the centre: the half chord squared
    if (half2 < 0.0) return none;
    float exit = sqrt(half2);
    float t = max(-exit, tMin);
    float dist = torusDistance(o + t * d, R, r);
    // The ray starts inside the tube: the hit is where it starts, as in double.
    if (dist < 0.0) return ExactHit(t, torusNormal(o + t * d, R));
    // 1e-5 is 1/500 of a pixel at 900x600 (a pixel is about 5e-3 shape units); a ray still
    // marching after this many steps grazes the surface: a silhouette pixel, left a miss.
    const float kStop = 1e-5;
    const int kMaxSteps = 512;
    bool found = false;
    for (int i = 0; i < kMaxSteps && t <= exit; ++i) {
        if (dist < kStop) {
            found = true;
            break;
        }
        t += dist;
        dist = torusDistance(o + t * d, R, r);
    }
    if (!found) return none;
    // Newton on the distance, whose derivative along the ray is normal . d: quadratic from 1e-5
    // unless the ray grazes (then |normal . d| is small and the step is kept short).
    for (int i = 0; i < 3; ++i) {
        vec3 p = o + t * d;
        float slope = dot(torusNormal(p, R), d);
        if (slope > -1e-3) break;  // grazing, or leaving: the marched point is as good
        float step = torusDistance(p, R, r) / slope;
        if (abs(step) > 2.0 * kStop) break;
        t -= step;
    }
    return ExactHit(t, torusNormal(o + t * d, R));
}

#endif

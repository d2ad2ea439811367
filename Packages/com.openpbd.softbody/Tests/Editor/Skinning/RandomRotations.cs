using System;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Skinning
{
    /// <summary>Seeded random rotations (uniform on SO(3), Shoemake 1992) and symmetric positive definite matrices.</summary>
    static class RandomRotations
    {
        public static quaternion Uniform(Random random)
        {
            double u1 = random.NextDouble(), u2 = 2 * Math.PI * random.NextDouble(), u3 = 2 * Math.PI * random.NextDouble();
            double a = Math.Sqrt(1 - u1), b = Math.Sqrt(u1);
            return new quaternion((float)(a * Math.Sin(u2)), (float)(a * Math.Cos(u2)), (float)(b * Math.Sin(u3)), (float)(b * Math.Cos(u3)));
        }

        /// <summary>A random unit axis.</summary>
        public static float3 Axis(Random random) => math.rotate(Uniform(random), new float3(0f, 0f, 1f));

        /// <summary>A rotation by a uniform random angle in [0, maxAngle] about a random axis.</summary>
        public static quaternion Within(Random random, float maxAngle) => quaternion.AxisAngle(Axis(random), (float)random.NextDouble() * maxAngle);

        /// <summary>S = Q diag(s) Q^T with stretches s in [min, max].</summary>
        public static float3x3 SymmetricPositiveDefinite(Random random, float min, float max)
        {
            var q = new float3x3(Uniform(random));
            float3 s = new float3((float)random.NextDouble(), (float)random.NextDouble(), (float)random.NextDouble()) * (max - min) + min;
            return math.mul(q, math.mul(new float3x3(s.x, 0f, 0f, 0f, s.y, 0f, 0f, 0f, s.z), math.transpose(q)));
        }

        /// <summary>The angle in radians of the rotation taking q1 to q2 (sign of the quaternion ignored).</summary>
        public static float Angle(quaternion q1, quaternion q2) =>
            2f * math.acos(math.min(1f, math.abs(math.dot(math.normalize(q1).value, math.normalize(q2).value))));
    }
}

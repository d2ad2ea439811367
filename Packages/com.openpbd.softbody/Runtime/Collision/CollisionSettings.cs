using System;

namespace OpenPbd.Collision
{
    /// <summary>Parameters of the collision solver (SI units).</summary>
    [Serializable]
    public struct CollisionSettings
    {
        /// <summary>Radius (m) of particles whose own radius is 0.</summary>
        public float DefaultRadius;

        /// <summary>Fastest a particle that starts inside a collider is pushed out (m/s).</summary>
        public float MaxDepenetrationSpeed;

        /// <summary>Extra distance (m) around each particle's swept bounds when gathering the frame's contact candidates.</summary>
        public float Margin;

        /// <summary>Accumulate the contact impulses on each collider (for two-way coupling with rigid bodies).</summary>
        public bool TwoWayCoupling;

        public static CollisionSettings Default => new CollisionSettings { DefaultRadius = 0.01f, MaxDepenetrationSpeed = 1f, Margin = 0.02f };

        public void Validate()
        {
            Check.NonNegative(DefaultRadius, nameof(DefaultRadius));
            Check.Positive(MaxDepenetrationSpeed, nameof(MaxDepenetrationSpeed));
            Check.NonNegative(Margin, nameof(Margin));
        }
    }
}

using System;
using System.Reflection;
using NUnit.Framework;
using OpenPbd.Components;
using UnityEngine;

namespace OpenPbd.Tests.Components
{
    /// <summary>
    /// A sleeping body wakes when any of its settings changes (<see cref="SoftbodySettings.Same"/> compares every field by
    /// hand, so as not to allocate): each serialized field, changed alone, must make the settings differ. A field added to
    /// SoftbodySettings but not to Same fails here.
    /// </summary>
    public class SoftbodySettingsSameTests
    {
        static object Changed(FieldInfo field, object value)
        {
            Type t = field.FieldType;
            if (t == typeof(int)) return (int)value + 1;
            if (t == typeof(float)) return (float)value * 2f + 1f;
            if (t == typeof(bool)) return !(bool)value;
            if (t == typeof(LayerMask)) return (LayerMask)(((LayerMask)value).value ^ 1);
            if (t.IsEnum)
                foreach (var other in Enum.GetValues(t))
                    if (!other.Equals(value)) return other;
            Assert.Fail($"SoftbodySettings.{field.Name} has a type ({t.Name}) this test cannot change: extend it");
            return null;
        }

        [Test]
        public void EveryFieldChangedAloneMakesTheSettingsDiffer()
        {
            var fields = typeof(SoftbodySettings).GetFields(BindingFlags.Public | BindingFlags.Instance);
            Assert.That(fields.Length, Is.GreaterThan(20), "the settings' fields were found");
            var original = SoftbodySettings.Default;
            Assert.That(SoftbodySettings.Same(original, SoftbodySettings.Default), Is.True, "equal settings are the same");
            foreach (var field in fields)
            {
                object boxed = original;
                field.SetValue(boxed, Changed(field, field.GetValue(boxed)));
                Assert.That(SoftbodySettings.Same(original, (SoftbodySettings)boxed), Is.False, $"{field.Name} changed alone");
                Assert.That(SoftbodySettings.Same((SoftbodySettings)boxed, original), Is.False, $"{field.Name} changed alone (swapped)");
            }
        }
    }
}

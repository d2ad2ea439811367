using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using System.Reflection.Metadata;
using System.Reflection.PortableExecutable;

namespace OpenPbd.PackageTool.Tests;

/// <summary>
/// Unity's NUnit 3.5 needs TestCaseSource and ValueSource members to be static. Reads a built test assembly's metadata
/// (without loading it) and lists source members that are instance members.
/// </summary>
static class StaticSourceRule
{
    public static List<string> NonStaticSources(string assemblyPath)
    {
        var found = new List<string>();
        using var pe = new PEReader(System.IO.File.OpenRead(assemblyPath));
        var md = pe.GetMetadataReader();
        foreach (var typeHandle in md.TypeDefinitions)
        {
            var type = md.GetTypeDefinition(typeHandle);
            var members = new Dictionary<string, bool>();
            foreach (var f in type.GetFields()) { var fd = md.GetFieldDefinition(f); members[md.GetString(fd.Name)] = (fd.Attributes & FieldAttributes.Static) != 0; }
            foreach (var m in type.GetMethods()) { var d = md.GetMethodDefinition(m); members[md.GetString(d.Name)] = (d.Attributes & MethodAttributes.Static) != 0; }
            foreach (var p in type.GetProperties())
            {
                var pd = md.GetPropertyDefinition(p);
                var getter = pd.GetAccessors().Getter;
                if (!getter.IsNil) members[md.GetString(pd.Name)] = (md.GetMethodDefinition(getter).Attributes & MethodAttributes.Static) != 0;
            }
            foreach (var m in type.GetMethods())
            {
                var method = md.GetMethodDefinition(m);
                var attributes = method.GetCustomAttributes().Concat(method.GetParameters().SelectMany(ph => md.GetParameter(ph).GetCustomAttributes()));
                foreach (var ah in attributes)
                {
                    var a = md.GetCustomAttribute(ah);
                    if (a.Constructor.Kind != HandleKind.MemberReference) continue;
                    var parent = md.GetMemberReference((MemberReferenceHandle)a.Constructor).Parent;
                    if (parent.Kind != HandleKind.TypeReference) continue;
                    var attrName = md.GetString(md.GetTypeReference((TypeReferenceHandle)parent).Name);
                    if (attrName != "TestCaseSourceAttribute" && attrName != "ValueSourceAttribute") continue;
                    var reader = md.GetBlobReader(a.Value);
                    reader.ReadUInt16();
                    var source = reader.ReadSerializedString();
                    if (source != null && members.TryGetValue(source, out var isStatic) && !isStatic)
                        found.Add($"{md.GetString(type.Name)}.{source}");
                }
            }
        }
        return found;
    }
}

using System;
using System.Linq;

namespace OpenPbd.Cli
{
    static class Program
    {
        const string Usage = @"usage:
  openpbd simulate [file.json|file.jbeam|folder] [--frames N] [--dt s] [--substeps n] [--iterations i]
                   [--mode sequential|colored] [--report out.json] [--every k] [JBeam parts]
                   [--png film.png [--png-frames a,b,c]] [--gif run.gif [--gif-every k]] [--camera yaw,pitch]
  openpbd inspect <file.jbeam|folder|file.json> [--json] [JBeam parts]
  openpbd parse-bench <file.jbeam|folder|file.json> [--seconds s] | --generate N
  openpbd bench [--seconds s] [--part all|sticks|scaling|crossover|world|locality] [--plot file.png]
  openpbd bench report [--quick] [--out DIR] [--docs]   (speed against error: report.md, runs.csv, plots in DIR)
  openpbd gizmo-picture [out.png]   (default: the manual's Documentation~/images/gizmo-strain.png)
A folder is a JBeam vehicle folder: every .jbeam file under it.
JBeam parts: one body is assembled from a root part (slotType ""main"") and the parts its slots choose:
  --part NAME        the root part (default: the ""main"" part, else the first part no slot takes)
  --config FILE.pc   a BeamNG vehicle configuration: its ""parts"" (slot: part) and ""vars""
  --slot SLOT=PART   the part for a slot, repeatable, after --config (SLOT= empties the slot)
With no arguments: simulate Assets/Resources/OpenPbd/clothesline.json.";

        internal static int Main(string[] args)
        {
            // Numbers are written as the files and the README write them, whatever the machine's locale.
            System.Globalization.CultureInfo.CurrentCulture = System.Globalization.CultureInfo.InvariantCulture;
            try
            {
                string command = args.Length == 0 ? "simulate" : args[0];
                var rest = args.Skip(1);
                switch (command)
                {
                    case "simulate": return SimulateCommand.Run(rest);
                    case "bench" when args.Length > 1 && args[1] == "report": return Report.BenchReportCommand.Run(rest.Skip(1));
                    case "bench": return BenchCommand.Run(rest);
                    case "inspect": return InspectCommand.Run(rest);
                    case "parse-bench": return ParseBenchCommand.Run(rest);
                    case "gizmo-picture": return GizmoPictureCommand.Run(rest);
                    case "help": case "--help": case "-h": Console.WriteLine(Usage); return 0;
                    default: throw new UsageException($"unknown command '{command}'");
                }
            }
            catch (UsageException e)
            {
                Console.Error.WriteLine("openpbd: " + e.Message);
                Console.Error.WriteLine(Usage);
                return 2;
            }
        }
    }
}

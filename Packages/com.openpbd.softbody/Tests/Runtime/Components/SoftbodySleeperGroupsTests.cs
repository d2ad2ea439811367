using System.Collections;
using System.Collections.Generic;
using NUnit.Framework;
using OpenPbd.Components;
using OpenPbd.Solver;
using UnityEngine;
using UnityEngine.TestTools;

namespace OpenPbd.Tests.Components
{
    /// <summary>
    /// PlayMode: sleeping bodies near each other share one scene query a step (SoftbodyWorld.LastSleeperQueries counts the
    /// queries, never times them), and a change in the scene still wakes exactly the sleepers it reaches: each kind of
    /// change near one sleeper of a row wakes that one alone, and after random changes every sleeper left asleep would
    /// find nothing changed by its own query (SceneColliders.SceneChanged, the exact check).
    /// </summary>
    public class SoftbodySleeperGroupsTests
    {
        SoftbodyScene m_Scene;

        [SetUp] public void SetUp() => m_Scene = new SoftbodyScene();
        [TearDown] public void TearDown() => m_Scene.Dispose();

        static SoftbodySettings Settings() => SoftbodyScene.SleepTestSettings();

        /// <summary><paramref name="count"/> 0.5 m jelly cubes 1.5 m apart along x on one ground, stepped until all sleep.</summary>
        IEnumerator RowAsleep(List<Softbody> row, int count, float spacing = 1.5f)
        {
            m_Scene.Ground(new Vector3(spacing * (count - 1) * 0.5f, 0f, 0f), spacing * count + 10f);
            for (int k = 0; k < count; k++) row.Add(m_Scene.Cube(new Vector3(spacing * k, 0.3f, 0f), 0.5f, 0.125f, 1e-6f, Settings()));
            yield return UntilAllAsleep(row);
        }

        /// <summary>A static 0.2 m x 1 m x 1 m wall whose face is 4 cm beside the +x side of the cube centred at x = <paramref name="x"/>: in range, not touching.</summary>
        GameObject WallBeside(float x)
        {
            var wall = m_Scene.Track(new GameObject("wall"));
            wall.transform.position = new Vector3(x + 0.36f, 0.5f, 0f);
            wall.AddComponent<BoxCollider>().size = new Vector3(0.2f, 1f, 1f);
            return wall;
        }

        [UnityTest]
        public IEnumerator SleepersOnOneGroundShareOneQueryAStep()
        {
            var row = new List<Softbody>();
            yield return RowAsleep(row, 6);
            for (int i = 0; i < 20; i++)
            {
                yield return new WaitForFixedUpdate();
                Assert.That(SoftbodyWorld.LastSleeperQueries, Is.EqualTo(1), "six sleepers, nothing changes: one query for all (alone, six)");
            }
            Assert.That(SoftbodyWorld.LastSleeperGroups, Is.EqualTo(1));
            Assert.That(row.TrueForAll(b => b.IsSleeping), Is.True);
        }

        public enum Change { Teleport, TeleportAway, Turn, Appear, Disable, Destroy, Layer, DynamicPush }

        [UnityTest] public IEnumerator TeleportingAColliderNearOneSleeperWakesItAlone() => ChangeNearOneSleeper(Change.Teleport);
        [UnityTest] public IEnumerator TeleportingAColliderAwayFromOneSleeperWakesItAlone() => ChangeNearOneSleeper(Change.TeleportAway);
        [UnityTest] public IEnumerator TurningAColliderNearOneSleeperWakesItAlone() => ChangeNearOneSleeper(Change.Turn);
        [UnityTest] public IEnumerator AColliderAppearingNearOneSleeperWakesItAlone() => ChangeNearOneSleeper(Change.Appear);
        [UnityTest] public IEnumerator DisablingAColliderNearOneSleeperWakesItAlone() => ChangeNearOneSleeper(Change.Disable);
        [UnityTest] public IEnumerator DestroyingAColliderNearOneSleeperWakesItAlone() => ChangeNearOneSleeper(Change.Destroy);
        [UnityTest] public IEnumerator MovingAColliderNearOneSleeperToAnotherLayerWakesItAlone() => ChangeNearOneSleeper(Change.Layer);
        [UnityTest] public IEnumerator PushingADynamicRigidbodyNearOneSleeperWakesItAlone() => ChangeNearOneSleeper(Change.DynamicPush);

        /// <summary>A change to a wall beside the third of five sleepers: it wakes that one alone, which alone queries again.</summary>
        IEnumerator ChangeNearOneSleeper(Change change)
        {
            var row = new List<Softbody>();
            GameObject wall = change == Change.Appear ? null : WallBeside(1.5f * 2);
            Rigidbody rb = null;
            if (change == Change.DynamicPush)
            {
                rb = wall.AddComponent<Rigidbody>();
                rb.useGravity = false;
            }
            yield return RowAsleep(row, 5);
            Assert.That(row[2].SceneColliders.Colliders.Count, Is.EqualTo(change == Change.Appear ? 1 : 2), "the wall in the third cube's range");
            switch (change)
            {
                case Change.Teleport: wall.transform.position += new Vector3(-0.01f, 0f, 0f); break;
                case Change.TeleportAway: wall.transform.position = new Vector3(1.5f * 3.5f, 0.5f, 0f); break; // between the next two: in no one's range
                case Change.Turn: wall.transform.rotation = Quaternion.Euler(0f, 5f, 0f); break;
                case Change.Appear: WallBeside(1.5f * 2); break;
                case Change.Disable: wall.GetComponent<BoxCollider>().enabled = false; break;
                case Change.Destroy: Object.DestroyImmediate(wall.GetComponent<BoxCollider>()); break;
                case Change.Layer: wall.layer = 2; break; // Ignore Raycast: not in the bodies' collision layers
                case Change.DynamicPush: rb.velocity = new Vector3(0f, 0.1f, 0f); break;
            }
            yield return new WaitForFixedUpdate();
            for (int k = 0; k < row.Count; k++)
                Assert.That(row[k].IsSleeping, Is.EqualTo(k != 2), k == 2 ? "the cube beside the change woke" : $"cube {k}, out of its reach, sleeps on");
            Assert.That(row[2].LastWakeReason, Is.EqualTo(WakeReason.Contact));
            Assert.That(SoftbodyWorld.LastSleeperQueries, Is.EqualTo(2), "the group's query and the reached sleeper's own");
        }

        [UnityTest]
        public IEnumerator AChangeBetweenSleepersOutOfEachOnesReachWakesNoneAndCostsNoQueryOfTheirOwn()
        {
            var row = new List<Softbody>();
            var post = WallBeside(0f);
            post.transform.position = new Vector3(0.75f, 0.5f, 0f); // halfway between the first two cubes: 50 cm from each
            yield return RowAsleep(row, 4);
            for (int i = 0; i < 10; i++)
            {
                post.transform.position += new Vector3(0f, 0f, 0.01f); // moved every step, inside the group's box
                yield return new WaitForFixedUpdate();
                Assert.That(SoftbodyWorld.LastSleeperQueries, Is.EqualTo(1), "its bounds meet no sleeper's box");
            }
            Assert.That(row.TrueForAll(b => b.IsSleeping), Is.True);
        }

        [UnityTest]
        public IEnumerator AfterRandomChangesEverySleeperLeftAsleepWouldFindNothingChangedAlone()
        {
            var row = new List<Softbody>();
            var random = new System.Random(7);
            var posts = new List<GameObject>();
            for (int i = 0; i < 12; i++)
            {
                var post = m_Scene.Track(new GameObject("post " + i));
                post.transform.position = new Vector3((float)random.NextDouble() * 12f - 0.75f, 0.5f, 1.2f + (float)random.NextDouble());
                post.AddComponent<BoxCollider>().size = new Vector3(0.1f, 1f, 0.1f);
                posts.Add(post);
            }
            yield return RowAsleep(row, 8);
            int woken = 0, shared = 0, alone = 0;
            foreach (var b in row) b.WokeUp += (body, reason) => { if (reason == WakeReason.Contact) woken++; };
            for (int step = 0; step < 300; step++)
            {
                // Now and then a post moves (a little, or anywhere near the row), turns, leaves, comes back or changes layer.
                var post = posts[random.Next(posts.Count)];
                var collider = post.GetComponent<BoxCollider>();
                switch (random.Next(8))
                {
                    case 0: post.transform.position += new Vector3(0f, 0f, (float)random.NextDouble() * 0.1f - 0.05f); break;
                    case 1:
                    case 2: // beside a random cube, in its range or just out of it
                        float x = 1.5f * random.Next(row.Count) + (float)random.NextDouble() * 0.9f - 0.45f;
                        post.transform.position = new Vector3(x, 0.5f, 0.2f + (float)random.NextDouble() * 0.4f);
                        break;
                    case 3: post.transform.rotation = Quaternion.Euler(0f, random.Next(90), 0f); break;
                    case 4: collider.enabled = !collider.enabled; break;
                    case 5: post.layer = post.layer == 0 ? 2 : 0; break;
                }
                yield return new WaitForFixedUpdate();
                for (int k = 0; k < row.Count; k++)
                {
                    var body = row[k];
                    if (!body.IsSleeping) continue;
                    alone++;
                    Assert.That(body.SceneColliders.SceneChanged(body.Simulation.System, SoftbodyScene.Step), Is.False,
                        $"step {step}: cube {k} sleeps on, so its own exact check finds nothing changed");
                }
                shared += SoftbodyWorld.LastSleeperQueries;
            }
            Assert.That(woken, Is.GreaterThanOrEqualTo(5), "changes reached sleepers and woke them, several times");
            Assert.That(shared, Is.LessThan(alone / 2), "and the sleepers shared their queries");
        }

        [UnityTest]
        public IEnumerator SleepersInUpdateModeWhoseDtChangesEveryFrameStillShareOneQuery()
        {
            var row = new List<Softbody>();
            var settings = Settings();
            settings.updateMode = SoftbodyUpdateMode.Update;
            m_Scene.Ground(new Vector3(3f, 0f, 0f), 20f);
            for (int k = 0; k < 5; k++) row.Add(m_Scene.Cube(new Vector3(1.5f * k, 0.3f, 0f), 0.5f, 0.125f, 1e-6f, settings));
            for (int i = 0; i < 1000 && !row.TrueForAll(b => b.IsSleeping); i++)
            {
                Time.captureDeltaTime = i % 2 == 0 ? 0.02f : 0.015f; // the frame's dt alternates
                yield return null;
            }
            Assert.That(row.TrueForAll(b => b.IsSleeping), Is.True, "the row came to rest and fell asleep");
            for (int i = 0; i < 20; i++)
            {
                Time.captureDeltaTime = i % 3 == 0 ? 0.02f : i % 3 == 1 ? 0.015f : 0.0125f;
                yield return null;
                if (i >= 2) Assert.That(SoftbodyWorld.LastSleeperQueries, Is.EqualTo(1), $"frame {i}: a sleeper's box is swept over the longest dt so far, so a shorter one changes nothing");
            }
            Assert.That(row.TrueForAll(b => b.IsSleeping), Is.True);
        }

        [UnityTest]
        public IEnumerator AColliderSwitchedByAnotherBodysHandlersDuringTheStepIsNotMissed()
        {
            // B fell asleep with the wall beside it disabled. A's FellAsleep handler enables the wall and changes A's settings,
            // so that A wakes in the next step, and A's WokeUp handler disables the wall again: during that step, between the
            // sleepers' query and B's own turn. Whatever B's group saw, B must never sleep on with the wall enabled beside it.
            var row = new List<Softbody>();
            var wall = WallBeside(1.5f).GetComponent<BoxCollider>();
            wall.enabled = false;
            yield return RowAsleep(row, 2);
            Softbody a = row[0], b = row[1];
            int slept = 0;
            a.FellAsleep += body => { wall.enabled = true; if (slept++ < 2) a.settings.sleepSpeed *= 1.01f; };
            a.WokeUp += (body, reason) => { if (reason == WakeReason.Settings) wall.enabled = false; };
            for (int round = 0; round < 2; round++)
            {
                a.WakeUp();
                a.Sleep();
                Assert.That(wall.enabled, Is.True);
                yield return new WaitForFixedUpdate();
                Assert.That(a.LastWakeReason, Is.EqualTo(WakeReason.Settings), "A woke in the step, its handler switching the wall off");
                if (round == 0)
                {
                    Assert.That(b.IsSleeping, Is.False, "B's check ran with its group's query, when the wall was on beside it");
                    Assert.That(b.LastWakeReason, Is.EqualTo(WakeReason.Contact));
                }
                Assert.That(!b.IsSleeping || !b.SceneColliders.SceneChanged(b.Simulation.System, SoftbodyScene.Step), Is.True,
                    $"round {round}: B awake, or its own check finds nothing changed");
            }
            a.WakeUp();
            a.Sleep(); // the third time A stays asleep, and the wall on
            yield return SoftbodyScene.FixedSteps(2);
            Assert.That(wall.enabled, Is.True);
            Assert.That(!b.IsSleeping || !b.SceneColliders.SceneChanged(b.Simulation.System, SoftbodyScene.Step), Is.True, "B awake, or asleep with the wall in its baseline");
        }

        [UnityTest]
        public IEnumerator APinnedSleeperWokenAndAsleepAgainWithinAStepChecksAgainstTheSceneItSawAwake()
        {
            // Every particle of B pinned: woken and stepped, it falls asleep again with its box bit for bit the same. Its
            // WokeUp handler moves the wall beside it before its frame and its FellAsleep handler moves it back after:
            // its last frame saw the wall elsewhere, so its own check must run again, and wake it.
            var row = new List<Softbody>();
            var wall = WallBeside(1.5f);
            yield return RowAsleep(row, 2);
            Softbody b = row[1];
            b.WakeUp();
            for (int i = 0; i < b.ParticleCount; i++) b.Pin(i);
            b.settings.sleepTime = 0f;
            b.Sleep();
            yield return SoftbodyScene.FixedSteps(3);
            Assert.That(b.IsSleeping, Is.True, "pinned, asleep after its first step");
            var box = b.WorldBounds;
            Vector3 at = wall.transform.position;
            bool moved = false;
            b.WokeUp += (body, reason) => { if (!moved) wall.transform.position = at + new Vector3(0.01f, 0f, 0f); };
            b.FellAsleep += body => { if (!moved) { moved = true; wall.transform.position = at; } };
            b.settings.gravityScale *= 0.5f; // wakes it at the next step, in its BeginStep
            yield return new WaitForFixedUpdate();
            Assert.That(moved, Is.True, "woken, stepped with the wall moved, asleep again with it back");
            Assert.That(b.IsSleeping, Is.True);
            Assert.That(b.WorldBounds.Min, Is.EqualTo(box.Min), "the same box");
            int frame = b.Simulation.Frame;
            yield return new WaitForFixedUpdate();
            Assert.That(b.LastWakeReason, Is.EqualTo(WakeReason.Contact), "its own check saw the wall moved since its frame");
            Assert.That(b.Simulation.Frame, Is.EqualTo(frame + 1), "and it stepped (asleep again after, with sleepTime 0)");
        }

        [UnityTest]
        public IEnumerator AChildColliderDetachedFromASleeperWakesIt()
        {
            var row = new List<Softbody>();
            var wall = WallBeside(1.5f);
            yield return RowAsleep(row, 2);
            wall.transform.SetParent(row[1].transform, true); // now its own: its check leaves it out
            yield return new WaitForFixedUpdate();
            Assert.That(row[1].IsSleeping, Is.False, "woken: the wall left its range, as its own check sees it");
            yield return UntilAllAsleep(row);
            Assert.That(row[1].SceneColliders.Colliders.Count, Is.EqualTo(1), "asleep again with the ground alone in range");
            wall.transform.SetParent(null, true); // detached where it stands: the same pose, bounds and layer
            yield return new WaitForFixedUpdate();
            Assert.That(row[1].IsSleeping, Is.False, "the detached wall came into its range");
            Assert.That(row[1].LastWakeReason, Is.EqualTo(WakeReason.Contact));
            Assert.That(row[0].IsSleeping, Is.True);
        }

        /// <summary>Steps until every body sleeps (at most 10 s), failing otherwise, and one step more: the last to fall asleep has had its first check.</summary>
        static IEnumerator UntilAllAsleep(List<Softbody> row)
        {
            for (int i = 0; i < 500 && !row.TrueForAll(b => b.IsSleeping); i++) yield return new WaitForFixedUpdate();
            Assert.That(row.TrueForAll(b => b.IsSleeping), Is.True, "all came to rest and fell asleep");
            yield return new WaitForFixedUpdate();
        }

        [UnityTest]
        public IEnumerator ALoneSleeperAmongItsOwnChildCollidersQueriesOnceAStep()
        {
            var row = new List<Softbody>();
            yield return RowAsleep(row, 1);
            for (int i = 0; i < 24; i++) // its own colliders, in reach of its box: its own check leaves them out
            {
                var child = m_Scene.Track(new GameObject("own " + i));
                child.transform.SetParent(row[0].transform, false);
                child.transform.localPosition = new Vector3(-0.12f + 0.01f * i, 0f, 0f); // inside the cube
                child.AddComponent<SphereCollider>().radius = 0.01f;
            }
            yield return SoftbodyScene.FixedSteps(5);
            Assert.That(row[0].IsSleeping, Is.True);
            Assert.That(SoftbodyWorld.LastSleeperQueries, Is.EqualTo(1), "its own query alone: its group finds more than it has in range, every step");
        }

        [Test]
        public void SteppingAModeThatIsNotOneThrows()
        {
            Assert.Throws<System.ArgumentOutOfRangeException>(() => SoftbodyWorld.Step((SoftbodyUpdateMode)7, 0.02f));
        }

        [UnityTest]
        public IEnumerator ASleeperThrownAtAColliderItsGroupAlreadyFoundSeesIt()
        {
            var row = new List<Softbody>();
            var post = WallBeside(0f);
            post.transform.position = new Vector3(0.75f, 0.5f, 0f); // between the two cubes, in neither one's range at rest
            yield return RowAsleep(row, 2);
            yield return SoftbodyScene.FixedSteps(3);
            Assert.That(SoftbodyWorld.LastSleeperQueries, Is.EqualTo(1), "the group's query finds the post, unchanged");
            var thrown = row[1];
            for (int i = 0; i < thrown.ParticleCount; i++) thrown.AddImpulse(i, thrown.Particles.Masses[i] * new Vector3(-30f, 0f, 0f));
            thrown.Sleep(); // asleep before any step, at 30 m/s toward the post: its swept box now reaches it
            yield return new WaitForFixedUpdate();
            Assert.That(thrown.IsSleeping, Is.False, "its own check with its new box found the post its group had found all along");
            Assert.That(thrown.LastWakeReason, Is.EqualTo(WakeReason.Contact));
            Assert.That(row[0].IsSleeping, Is.True);
        }

        /// <summary>
        /// Eight cubes 1.1 m apart along x, each on a ground of its own, with five thin posts in each gap, in no cube's range:
        /// one group finds 35 posts where its members have 8 colliders in range, so it splits in halves of four.
        /// </summary>
        IEnumerator PostedRowAsleep(List<Softbody> row, List<BoxCollider> grounds)
        {
            for (int k = 0; k < 8; k++)
            {
                grounds.Add(m_Scene.Ground(new Vector3(1.1f * k, 0f, 0f), 0.9f));
                row.Add(m_Scene.Cube(new Vector3(1.1f * k, 0.3f, 0f), 0.5f, 0.125f, 1e-6f, Settings()));
                if (k == 0) continue;
                for (int i = 0; i < 5; i++)
                {
                    var post = m_Scene.Track(new GameObject("post"));
                    post.transform.position = new Vector3(1.1f * k - 0.55f, 0.5f, -0.2f + 0.1f * i);
                    post.AddComponent<BoxCollider>().size = new Vector3(0.05f, 1f, 0.05f);
                }
            }
            for (int i = 0; i < 500 && SoftbodyWorld.LastSleeperGroups < 2; i++) yield return new WaitForFixedUpdate();
            Assert.That(SoftbodyWorld.LastSleeperGroups, Is.EqualTo(2), "the row's group found the posts and split");
            Assert.That(row.TrueForAll(b => b.IsSleeping), Is.True);
        }

        [UnityTest]
        public IEnumerator SleepersWithCollidersBetweenThemSplitTheirGroupAndShareHalves()
        {
            var row = new List<Softbody>();
            yield return PostedRowAsleep(row, new List<BoxCollider>());
            yield return SoftbodyScene.FixedSteps(3);
            Assert.That(SoftbodyWorld.LastSleeperGroups, Is.EqualTo(2));
            Assert.That(SoftbodyWorld.LastSleeperQueries, Is.EqualTo(2), "one query per half (15 posts and 4 grounds each), where alone would be 8");
            Assert.That(row.TrueForAll(b => b.IsSleeping), Is.True);
        }

        [UnityTest]
        public IEnumerator TheGroundOfASleeperLeavingRightAfterItsGroupSplitWakesIt()
        {
            var row = new List<Softbody>();
            var grounds = new List<BoxCollider>();
            yield return PostedRowAsleep(row, grounds);
            grounds[7].enabled = false; // before the new half's first query, which finds nothing left near that cube
            yield return new WaitForFixedUpdate();
            Assert.That(row[7].IsSleeping, Is.False, "the cube whose ground went woke");
            Assert.That(row[7].LastWakeReason, Is.EqualTo(WakeReason.Contact));
            for (int k = 0; k < 7; k++) Assert.That(row[k].IsSleeping, Is.True, $"cube {k}");
        }

        [UnityTest]
        public IEnumerator SleepersFarApartWithNothingBetweenShareOneQuery()
        {
            var row = new List<Softbody>();
            m_Scene.Ground(Vector3.zero, 2f);
            m_Scene.Ground(new Vector3(20f, 0f, 0f), 2f);
            row.Add(m_Scene.Cube(new Vector3(0f, 0.3f, 0f), 0.5f, 0.125f, 1e-6f, Settings()));
            row.Add(m_Scene.Cube(new Vector3(20f, 0.3f, 0f), 0.5f, 0.125f, 1e-6f, Settings()));
            yield return UntilAllAsleep(row);
            yield return SoftbodyScene.FixedSteps(3);
            Assert.That(SoftbodyWorld.LastSleeperGroups, Is.EqualTo(1), "20 m apart, but the box between holds only their grounds");
            Assert.That(SoftbodyWorld.LastSleeperQueries, Is.EqualTo(1));
        }

        [UnityTest]
        public IEnumerator SleepersFarApartWithCollidersBetweenEndInGroupsOfTheirOwn()
        {
            var row = new List<Softbody>();
            for (int i = 0; i < 60; i++) // the 20 m between them full of posts, in neither one's range
            {
                var post = m_Scene.Track(new GameObject("post " + i));
                post.transform.position = new Vector3(2f + 16f * i / 59f, 0.5f, 0f);
                post.AddComponent<BoxCollider>().size = new Vector3(0.1f, 1f, 0.1f);
            }
            yield return RowAsleep(row, 2, 20f);
            yield return SoftbodyScene.FixedSteps(3);
            Assert.That(SoftbodyWorld.LastSleeperGroups, Is.EqualTo(2), "one group would query the 60 posts every step");
            Assert.That(SoftbodyWorld.LastSleeperQueries, Is.EqualTo(2), "one query each, as without groups");
            Assert.That(row.TrueForAll(b => b.IsSleeping), Is.True);
        }
    }
}

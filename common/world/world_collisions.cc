// FileParser: [COLLISIONS] directives (FORMATS.md §2.2), applied in order to the CollisionTable.
#include "world/world_parser.h"

namespace cuik::world {

void FileParser::ParseCollisions() {
  while (!AtStatementEnd()) ParseCollisionDirective();
}

// `[do not] check : all | selfcollisions | connected | obstacle | link, link-or-obstacle`.
void FileParser::ParseCollisionDirective() {
  const Token first = tokens_.Next();
  bool check = true;
  if (first.IsWord("DO")) {
    ExpectWord("NOT", "in 'do not check'");
    ExpectWord("CHECK", "in 'do not check'");
    check = false;
  } else if (!first.IsWord("CHECK")) {
    Fail(first, "expected 'check:' or 'do not check:', found " + Describe(first));
  }
  tokens_.Expect(":", "after CHECK");
  const Token target = tokens_.Next();
  CollisionTable& table = build_.collisions;
  if (target.IsWord("ALL")) {
    table.SetAll(first_link_, first_obstacle_, check);
    return;
  }
  if (target.IsWord("SELFCOLLISIONS")) {
    table.SetSelf(first_link_, check);
    return;
  }
  if (target.IsWord("CONNECTED")) {
    if (check) Fail(target, "only 'do not check: connected' exists");
    table.UncheckConnected(first_link_, build_.world.joints);
    return;
  }
  if (target.kind != TokenKind::kIdentifier)
    Fail(target, "expected all, selfcollisions, connected, an obstacle or 'link, link', found " +
                     Describe(target));
  const std::string name = ReadReference(target);
  const World& w = build_.world;
  if (!tokens_.Accept(",")) {
    const int obstacle = w.FindObstacle(name);
    if (obstacle < 0)
      Fail(target, "unknown obstacle '" + name + "'" +
                       (w.FindLink(name) >= 0 ? " (a single name must be an obstacle)" : ""));
    table.SetObstacle(first_link_, obstacle, check);
    return;
  }
  const int link = FindLinkOrFail(target, name, "");
  const Token other_at = tokens_.Next();
  if (other_at.kind != TokenKind::kIdentifier)
    Fail(other_at, "expected a link or obstacle name, found " + Describe(other_at));
  const std::string other = ReadReference(other_at);
  if (const int b = w.FindLink(other); b >= 0) {
    if (b == link) Fail(other_at, "a link cannot be checked against itself");
    table.SetLinkLink(link, b, check);
  } else if (const int o = w.FindObstacle(other); o >= 0) {
    table.SetLinkObstacle(link, o, check);  // the ground against an obstacle stays unchecked
  } else {
    Fail(other_at, "unknown link or obstacle '" + other + "'");
  }
}

}  // namespace cuik::world

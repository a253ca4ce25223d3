// Placeholder so that the stage's library exists until its first source lands.
namespace omokage {}
